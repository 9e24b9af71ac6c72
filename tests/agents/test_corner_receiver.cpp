// The corner receiver (agents/corner_receiver.h): the corner pass's lanes, the spot search
// against a full scan and its properties, the push forecast, pre-orienting before START, and
// the shot after a reception.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "agents/corner_receiver.h"
#include "agents/pass_lane.h"
#include "agents/push_play.h"
#include "agents/skill_rankings.h"
#include "corner_world.h"
#include "test_random.h"

using namespace mslsim;
using namespace mslsim::agents;
using test::kInf;
using test::our_corner;
using test::spot_bounds;
using test::SpotBounds;
using test::World;

// ---- corner_lane_margin ----------------------------------------------------------------------

TEST(CornerReceiver, CornerLaneMarginIsTheWorseOfTheSpotAndPoiLanes) {
  World w;
  const SetPiece sp = our_corner();
  const V2 spot(1, 8);
  EXPECT_EQ(corner_lane_margin(w.s, sp, spot), kInf);
  // The push POI: 0.5 * (0.6 + 2.0) = 1.3 m from the spot towards the goal (0, 11), direction
  // (-1, 3) / sqrt(10).
  const V2 poi = spot + 1.3 * V2(-1, 3) / std::sqrt(10.0);
  EXPECT_NEAR(poi.x(), 0.588904, 1e-6);
  EXPECT_NEAR(poi.y(), 9.233288, 1e-6);
  const LaneThreat th{0.11, 8.0, 0.1, 2.5};
  // An opponent near the POI lane's end, far from the spot lane: the POI lane decides.
  w.opponent(0.5, 9.8);
  const double to_spot = lane_margin(sp.ball, spot, w.s.opponents, th);
  const double to_poi = lane_margin(sp.ball, poi, w.s.opponents, th);
  EXPECT_LT(to_poi, to_spot);
  EXPECT_NEAR(corner_lane_margin(w.s, sp, spot), to_poi, 1e-9);
  // An opponent on the spot lane's middle: that lane decides (about -0.41 - reach).
  w.s.opponents.clear();
  w.opponent(3.75, 9.25);
  EXPECT_NEAR(corner_lane_margin(w.s, sp, spot), lane_margin(sp.ball, spot, w.s.opponents, th),
              1e-9);
  EXPECT_LT(corner_lane_margin(w.s, sp, spot), -0.41);
}

// ---- best_corner_spot ------------------------------------------------------------------------

TEST(CornerReceiver, BestCornerSpotWithoutOpponentsStaysPut) {
  World w;
  const SetPiece sp = our_corner();
  const V2 nominal = corner_spot(sp, w.p.set_play, w.f);
  EXPECT_NEAR((nominal - V2(1, 8)).norm(), 0.0, 1e-12);
  EXPECT_EQ(best_corner_spot(w.s, sp, nominal, nominal, w.p.set_play.corner_spot_drift_cost),
            nominal);
  // A current spot close to the nominal one is kept (no wandering) ...
  const V2 near = nominal + V2(0.2, -0.1);
  EXPECT_EQ(best_corner_spot(w.s, sp, nominal, near, w.p.set_play.corner_spot_drift_cost), near);
  // ... one far off it, with nothing to avoid, goes back to the nominal spot.
  const V2 far = nominal + V2(-2.0, 0.0);
  EXPECT_NEAR(
      (best_corner_spot(w.s, sp, nominal, far, w.p.set_play.corner_spot_drift_cost) - nominal)
          .norm(),
      0.0, 1e-12);
}

TEST(CornerReceiver, BestCornerSpotLeavesABlockedLane) {
  for (const double side : {1.0, -1.0}) {
    World w;
    const SetPiece sp = our_corner(side);
    const V2 nominal = corner_spot(sp, w.p.set_play, w.f);
    // One opponent halfway along the nominal lane.
    const V2 mid = 0.5 * (sp.ball + nominal);
    w.opponent(mid.x(), mid.y());
    const double before = corner_lane_margin(w.s, sp, nominal);
    ASSERT_LT(before, 0.0);
    const V2 got = best_corner_spot(w.s, sp, nominal, nominal, w.p.set_play.corner_spot_drift_cost);
    const double after = corner_lane_margin(w.s, sp, got);
    EXPECT_GT(after, before + 0.5) << got.transpose();
    // A spot clearing the lane by the clearance exists within the search (a brute-force scan
    // at 5 cm); the chosen one comes close to it (here 0.283 m at (+-0.5, 9.5)).
    double best_found = -kInf, nearest_clear = kInf;
    const SpotBounds b = spot_bounds(w);
    for (double dx = -2.5; dx <= 2.5; dx += 0.05)
      for (double dy = -2.5; dy <= 2.5; dy += 0.05) {
        const V2 q = nominal + V2(dx, dy);
        if (std::hypot(dx, dy) > 2.5 || q.y() > b.y_max || std::abs(q.x()) > b.x_max) continue;
        const double m = corner_lane_margin(w.s, sp, q);
        best_found = std::max(best_found, m);
        if (m >= w.p.set_play.corner_lane_clearance)
          nearest_clear = std::min(nearest_clear, std::hypot(dx, dy));
      }
    ASSERT_GT(best_found, w.p.set_play.corner_lane_clearance);
    // The clearance is a soft target traded against the drift
    // (agents.set_play.corner_spot_drift_cost per metre): the chosen spot clears the lane by the
    // clearance less at most what drifting on to the nearest fully clear spot (5 cm scan) would
    // cost, plus half a search cell's diagonal.
    EXPECT_GE(after, w.p.set_play.corner_lane_clearance -
                         w.p.set_play.corner_spot_drift_cost *
                             (nearest_clear - (got - nominal).norm() +
                              w.p.set_play.corner_spot_grid * std::sqrt(0.5)))
        << got.transpose() << " nearest clear spot " << nearest_clear << " m off";
    EXPECT_LE((got - nominal).norm(), w.p.set_play.corner_spot_search + 1e-9);
  }
}

TEST(CornerReceiver, BestCornerSpotStaysInItsRegionAndIsStable) {
  test::Noise n(104);
  int dearer_nearer = 0;
  for (int k = 0; k < 1000; ++k) {
    World w;
    const SetPiece sp = our_corner(k % 2 ? 1.0 : -1.0);
    const int m = k % 6;  // 0..5 opponents in the attacking third
    for (int i = 0; i < m; ++i) w.opponent(n.uniform(-6.5, 6.5), n.uniform(4.0, 10.7));
    const V2 nominal = corner_spot(sp, w.p.set_play, w.f);
    const SpotBounds b = spot_bounds(w);
    // The current spot: the nominal one, or any admissible spot of the search.
    V2 current = nominal;
    if (k % 3 == 0) {
      do {
        current = nominal + V2(n.uniform(-2.5, 2.5), n.uniform(-2.5, 2.5));
      } while ((current - nominal).norm() > 2.5 || current.y() > b.y_max ||
               std::abs(current.x()) > b.x_max || (current - sp.ball).norm() < b.keep);
    }
    const V2 got = best_corner_spot(w.s, sp, nominal, current, w.p.set_play.corner_spot_drift_cost);
    EXPECT_LE((got - nominal).norm(), w.p.set_play.corner_spot_search + 1e-9) << k;
    EXPECT_LE(got.y(), b.y_max + 1e-9) << k;
    EXPECT_LE(std::abs(got.x()), b.x_max + 1e-9) << k;
    EXPECT_GE((got - sp.ball).norm(), b.keep - 1e-9) << k;
    // Moving farther off the nominal spot than the current one only for a better lane.
    const double clr = w.p.set_play.corner_lane_clearance;
    if (got != current && (got - nominal).norm() > (current - nominal).norm() + 1e-9) {
      EXPECT_GT(std::min(corner_lane_margin(w.s, sp, got), clr),
                std::min(corner_lane_margin(w.s, sp, current), clr))
          << k;
    }
    // No wandering: from the chosen spot, the same scene keeps it.
    EXPECT_EQ(best_corner_spot(w.s, sp, nominal, got, w.p.set_play.corner_spot_drift_cost), got)
        << k;
    // A dearer drift (a pusher's, agents.set_play.corner_push_drift_cost) never ends farther off
    // the nominal spot: maximising min(margin, clearance) - cost x drift, the best drift cannot
    // grow with the cost (if the dearer search chose a farther spot, the cheaper one would
    // prefer it too, and the other way round: both would be ties).
    const V2 cheap = best_corner_spot(w.s, sp, nominal, nominal, 0.2);
    const V2 dear = best_corner_spot(w.s, sp, nominal, nominal, 0.5);
    EXPECT_LE((dear - nominal).norm(), (cheap - nominal).norm() + 1e-9) << k;
    dearer_nearer += (dear - nominal).norm() < (cheap - nominal).norm() - 1e-9;
  }
  EXPECT_GT(dearer_nearer, 10);  // the cost does change the choice in some defences
}

// The search's pruning and order are a speed-up only: the definition — every grid point within
// the search radius, in front of the goal area, on the field and outside the keep distance, row
// by row, a point replacing the best only when strictly better, the current spot first with its
// bonus — picks the same spot, over many random defences (a second method, no pruning).
TEST(CornerReceiver, BestCornerSpotIsTheFullScansChoice) {
  test::Noise n(606);
  int moved = 0;
  for (int k = 0; k < 300; ++k) {
    World w;
    const SetPiece sp = our_corner(k % 2 ? 1.0 : -1.0);
    const V2 nominal = corner_spot(sp, w.p.set_play, w.f);
    const int opponents = 1 + k % 5;
    for (int o = 0; o < opponents; ++o)
      w.opponent(n.uniform(-3.0, 6.5) * (k % 2 ? 1.0 : -1.0), n.uniform(5.0, 10.5));
    const V2 current = nominal + V2(n.uniform(-1, 1), n.uniform(-1, 1));
    const SpotBounds b = spot_bounds(w);
    const double clearance = w.p.set_play.corner_lane_clearance;
    const auto score = [&](const V2& q) {
      return std::min(corner_lane_margin(w.s, sp, q), clearance) -
             w.p.set_play.corner_spot_drift_cost * (q - nominal).norm();
    };
    V2 want = current;
    double best = score(current) + w.p.set_play.corner_spot_keep_bonus;
    const int steps = static_cast<int>(
        std::floor(w.p.set_play.corner_spot_search / w.p.set_play.corner_spot_grid));
    for (int i = -steps; i <= steps; ++i)
      for (int j = -steps; j <= steps; ++j) {
        const V2 q = nominal + w.p.set_play.corner_spot_grid * V2(i, j);
        if ((q - nominal).norm() > w.p.set_play.corner_spot_search || q.y() > b.y_max ||
            std::abs(q.x()) > b.x_max || (q - sp.ball).norm() < b.keep)
          continue;
        const double v = score(q);
        if (v > best) {
          best = v;
          want = q;
        }
      }
    const V2 got = best_corner_spot(w.s, sp, nominal, current, w.p.set_play.corner_spot_drift_cost);
    EXPECT_EQ(got, want) << "case " << k << ": " << got.transpose() << " vs " << want.transpose();
    moved += got != current ? 1 : 0;
  }
  EXPECT_GT(moved, 30);
}

// ---- the push forecast, the spot before START, pre-orienting, the shot after a reception -----

// With no taker chosen yet the receiver stands at the push's spot (as without the forecast);
// with one, the push ranks from a spot before the goal and not from one far out of the
// pusher's zone (§3.3.1.2's trapezium, agents.push.zone.depth = 6.5 m from the goal line).
TEST(CornerReceiver, ThePushForecast) {
  World w;
  const SetPiece sp = our_corner();
  EXPECT_TRUE(push_would_rank(nullptr, sp.ball, 4, 3, 0.0, V2(1, 8)));
  w.s.self_id = 4;
  w.s.self.pos = sp.ball + V2(0.3, 0.3);
  EXPECT_TRUE(push_would_rank(&w.s, sp.ball, 4, 3, 0.0, V2(1, 8)));
  EXPECT_FALSE(push_would_rank(&w.s, sp.ball, 4, 3, 0.0, V2(1, 2)));
}

// Before START the spot is judged on the evaluation ticks only; a pass play with open lanes stays
// at its nominal spot, and leaves it for a better lane when a defender stands on it.
TEST(CornerReceiver, TheSpotBeforeStart) {
  World w;
  const SetPiece sp = our_corner();
  const V2 nominal = corner_spot(sp, w.p.set_play, w.f);
  w.s.self_id = 3;
  w.s.self.pos = nominal;
  CornerReceiverState st = corner_receiver_spot(
      {}, {w.s, sp, nominal, CornerPositioning::Pass, false, nullptr, 0, sp.ball});
  EXPECT_TRUE(st.spot_set);
  EXPECT_EQ(st.spot, nominal);
  const V2 mid = 0.5 * (sp.ball + nominal);
  w.opponent(mid.x(), mid.y());
  // Not an evaluation tick: the spot stays.
  EXPECT_EQ(corner_receiver_spot(
                st, {w.s, sp, nominal, CornerPositioning::Pass, false, nullptr, 0, sp.ball})
                .spot,
            nominal);
  const CornerReceiverState moved = corner_receiver_spot(
      st, {w.s, sp, nominal, CornerPositioning::Pass, true, nullptr, 0, sp.ball});
  EXPECT_NE(moved.spot, nominal);
  EXPECT_GT(corner_lane_margin(w.s, sp, moved.spot), corner_lane_margin(w.s, sp, nominal) + 0.5);
  // While a setup decision is pending the receiver stands at its nominal spot, whatever blocks it,
  // and searches afresh once decided.
  const CornerReceiverState pending = corner_receiver_spot(
      moved, {w.s, sp, nominal, CornerPositioning::Nominal, true, nullptr, 0, sp.ball});
  EXPECT_EQ(pending.spot, nominal);
  EXPECT_FALSE(pending.spot_set);
}

// Pre-orienting before START: only the attacker assist at an own corner, not for a pass play, a
// pending decision, or a shared positioning whose receiver stands where the push would not rank;
// a push play waits in the push pose, a shared positioning only turns at its spot.
TEST(CornerReceiver, PreOrientingBeforeStart) {
  World w;
  const SetPiece sp = our_corner();
  w.s.self_id = 3;
  w.s.self.pos = V2(1, 8);
  MotionGoal at_spot;
  at_spot.target = V2(1, 8);
  at_spot.heading = 0.3;
  EXPECT_FALSE(
      corner_preorient(w.s, at_spot, sp, Role::AttackerAssist, CornerPositioning::Pass, true));
  EXPECT_FALSE(
      corner_preorient(w.s, at_spot, sp, Role::AttackerAssist, CornerPositioning::Nominal, true));
  EXPECT_FALSE(
      corner_preorient(w.s, at_spot, sp, Role::AttackerAssist, CornerPositioning::Shared, false));
  EXPECT_FALSE(
      corner_preorient(w.s, at_spot, sp, Role::DefenderMain, CornerPositioning::Push, true));
  SetPiece theirs = sp;
  theirs.ours = false;
  EXPECT_FALSE(
      corner_preorient(w.s, at_spot, theirs, Role::AttackerAssist, CornerPositioning::Push, true));
  const auto turned =
      corner_preorient(w.s, at_spot, sp, Role::AttackerAssist, CornerPositioning::Shared, true);
  ASSERT_TRUE(turned);
  EXPECT_EQ(turned->target, at_spot.target);
  const auto pushing =
      corner_preorient(w.s, at_spot, sp, Role::AttackerAssist, CornerPositioning::Push, true);
  ASSERT_TRUE(pushing);
  EXPECT_DOUBLE_EQ(pushing->heading, turned->heading);
  // The pose the pusher's own step gives for the planned POI (1.3 m towards the goal target).
  PushTask task;
  task.spot = at_spot.target;
  task.shooter = sp.ball;
  task.target = push_target(w.s, at_spot.target);
  task.planned_poi =
      at_spot.target + (task.target - at_spot.target).normalized() * planned_poi_distance(w.p.push);
  EXPECT_EQ(pushing->target, pusher_step(w.s, task, false).goal.target);
}
