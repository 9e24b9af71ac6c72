// The corner play's geometry (set_plays.h, motion.h, skill_rankings.h, world_model.h) against
// independent expectations: hand-worked cases, brute-force scans and seeded property tests.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "agents/motion.h"
#include "agents/corner_receiver.h"
#include "agents/pass_lane.h"
#include "agents/set_plays.h"
#include "agents/skill_rankings.h"
#include "agents/world_model.h"
#include "matches/agent_params.h"
#include "test_random.h"

using namespace mslsim;
using namespace mslsim::agents;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A scene on the 2024 field with the parameters the hand-worked values below assume, set
// explicitly so that a change of a configuration default does not silently change the cases.
const AgentParams& default_params() {
  static const AgentParams d = agent_params(Config::defaults());
  return d;
}

struct World {
  AgentParams p = default_params();
  FieldGeometry f = kFieldMsl2024;
  Scene s;
  World() {
    p.robot.radius = 0.3;
    p.robot.ball_radius = 0.11;
    p.robot.max_speed = 5.0;
    p.robot.max_accel = 2.5;
    p.robot.with_ball_omega = 2.5;
    p.kick.pass_speed_max = 8.0;
    p.push.poi_min_dist = 0.6;
    p.push.poi_max_dist = 2.0;
    p.set_play.distance_margin = 0.3;
    p.set_play.corner_receiver_dist = 3.0;
    p.set_play.corner_receiver_x = 1.0;
    p.set_play.corner_spot_search = 2.5;
    p.set_play.corner_lane_clearance = 0.3;
    p.set_play.corner_spot_grid = 0.5;
    p.set_play.corner_spot_drift_cost = 0.2;
    p.set_play.corner_spot_keep_bonus = 0.1;
    p.set_play.defender_reaction = 0.1;
    p.defence.block_dist = 3.5;
    p.defence.mark_dist = 1.0;
    p.defence.mark_zone = 8.0;
    p.defence.set_piece_man_marking = false;
    p.skill_selector.pass_pressure_time = 1.0;
    s.field = &f;
    s.params = &p;
    s.self_id = 2;
    s.bdf = p.model.bdf;
    for (int i = 0; i < kRobotsPerTeam; ++i) s.mates[i].id = i + 1;
  }
  World(const World&) = delete;  // the scene points into this object
  World& operator=(const World&) = delete;
  void opponent(double x, double y) { s.opponents.push_back({V2(x, y), p.robot.radius}); }
};

// Our corner on the right (team frame: the opponent goal at +y).
SetPiece our_corner(double side = 1.0) {
  SetPiece sp;
  sp.kind = RefboxCommandKind::Corner;
  sp.ours = true;
  sp.ball = V2(side * 6.5, 10.5);
  return sp;
}

// ---- brute-force references -------------------------------------------------------------------

double reach(double along, const LaneThreat& th) {
  const double moving = std::max(0.0, along / th.ball_speed - th.reaction);
  return 0.5 * th.accel * moving * moving;
}

// The lane from -> to sampled at n + 1 evenly spaced points: fn(point, distance along).
template <class Fn>
void for_lane_samples(const V2& from, const V2& to, int n, Fn fn) {
  const double len = (to - from).norm();
  for (int i = 0; i <= n; ++i) {
    const double f = static_cast<double>(i) / n;
    fn(V2(from + f * (to - from)), f * len);
  }
}

// The header's definition by a second method: the point of the lane nearest each opponent
// found by sampling, its clearance less the reach at the time the ball passes that point.
double sampled_closest_point_margin(const V2& from, const V2& to, const std::vector<strategy::Circle>& opps,
                                    const LaneThreat& th, int n) {
  double least = kInf;
  for (const auto& o : opps) {
    double best = kInf, at = 0.0;
    for_lane_samples(from, to, n, [&](const V2& q, double along) {
      const double d = (q - o.centre).norm();
      if (d < best) {
        best = d;
        at = along;
      }
    });
    least = std::min(least, best - o.radius - th.ball_radius - reach(at, th));
  }
  return least;
}

// The physical margin: the least, over every point of the lane, of the opponent's clearance
// to it less what it covers before the ball is there.
double sampled_interception_margin(const V2& from, const V2& to, const std::vector<strategy::Circle>& opps,
                                   const LaneThreat& th, int n) {
  double least = kInf;
  for (const auto& o : opps)
    for_lane_samples(from, to, n, [&](const V2& q, double along) {
      least = std::min(least, (q - o.centre).norm() - o.radius - th.ball_radius - reach(along, th));
    });
  return least;
}

}  // namespace

// ---- lane_margin -----------------------------------------------------------------------------

TEST(CornerPlayGeometry, LaneMarginHandWorkedCases) {
  const LaneThreat th{0.11, 8.0, 0.1, 2.5};
  const auto one = [&](const V2& from, const V2& to, const V2& c) {
    const std::vector<strategy::Circle> o{{c, 0.3}};
    return lane_margin(from, to, o, th);
  };
  // Beside the middle of an 8 m lane, 1 m off: at the nearest point gap 1 - 0.3 - 0.11 = 0.59;
  // the ball passes after 4 / 8 = 0.5 s, the opponent moves for 0.4 s: 0.5 * 2.5 * 0.16 = 0.2 m,
  // 0.39. A little further on its reach has grown faster than its distance: the least is lower.
  const double beside = one(V2(0, 0), V2(8, 0), V2(4, 1));
  EXPECT_LT(beside, 0.39);
  EXPECT_NEAR(beside, sampled_interception_margin(V2(0, 0), V2(8, 0), {{V2(4, 1), 0.3}}, th, 20000), 1e-3);
  // Beyond the end of a 4 m lane, 2 m on: gap 1.59; the ball arrives at the end after 0.5 s.
  EXPECT_NEAR(one(V2(0, 0), V2(4, 0), V2(6, 0)), 1.39, 1e-12);
  // Behind the passer: the nearest point is the start, passed at t = 0: no reach.
  EXPECT_NEAR(one(V2(0, 0), V2(4, 0), V2(-1, 0)), 0.59, 1e-12);
  // Passed before the reaction is over (2 / 8 = 0.25 s < 0.5 s): the bare gap 0.8 - 0.41.
  {
    const LaneThreat slow{0.11, 8.0, 0.5, 2.5};
    const std::vector<strategy::Circle> o{{V2(2, 0.8), 0.3}};
    EXPECT_NEAR(lane_margin(V2(0, 0), V2(8, 0), o, slow), 0.39, 1e-12);
  }
  // On the lane: overlapping by 0.41 and 0.2 m more reach.
  EXPECT_NEAR(one(V2(0, 0), V2(8, 0), V2(4, 0)), -0.61, 1e-12);
  // A rotated copy of the first case (the lane along (3, 4) / 5, the opponent 1 m to its left).
  EXPECT_NEAR(one(V2(1, 1), V2(1 + 8 * 0.6, 1 + 8 * 0.8), V2(1 + 4 * 0.6 - 0.8, 1 + 4 * 0.8 + 0.6)), beside, 1e-9);
  // Several opponents: the worst counts; none: nothing to fear.
  const std::vector<strategy::Circle> two{{V2(4, 1), 0.3}, {V2(-1, 0), 0.3}};
  EXPECT_NEAR(lane_margin(V2(0, 0), V2(8, 0), two, th), beside, 1e-12);
  EXPECT_EQ(lane_margin(V2(0, 0), V2(8, 0), std::vector<strategy::Circle>{}, th), kInf);
}

TEST(CornerPlayGeometry, LaneMarginWithoutReachIsTheSampledClearance) {
  // No acceleration: the margin is the lane's clearance from the housings, which a dense
  // sampling of the segment gives to within its spacing.
  test::Noise n(101);
  const LaneThreat th{0.11, 8.0, 0.1, 0.0};
  for (int k = 0; k < 1000; ++k) {
    const V2 from(n.uniform(-7, 7), n.uniform(-11, 11)), to(n.uniform(-7, 7), n.uniform(-11, 11));
    std::vector<strategy::Circle> opps;
    const int m = 1 + k % 3;
    for (int i = 0; i < m; ++i) opps.push_back({V2(n.uniform(-7, 7), n.uniform(-11, 11)), n.uniform(0.2, 0.4)});
    const double expected = sampled_interception_margin(from, to, opps, th, 4000);
    // Sample spacing <= 27 m / 4000: the sampled minimum lies above the true one by < spacing^2 / gap
    // away from the lane, by < spacing on it.
    EXPECT_NEAR(lane_margin(from, to, opps, th), expected, 7e-3) << k;
    EXPECT_LE(lane_margin(from, to, opps, th), expected + 1e-12) << k;
  }
}

TEST(CornerPlayGeometry, LaneMarginIsNeverAboveTheClosestPointMargin) {
  // With the reach term: never more optimistic than the margin at each opponent's nearest point
  // (found here by sampling), which the least over the lane includes.
  test::Noise n(102);
  for (int k = 0; k < 1000; ++k) {
    const LaneThreat th{0.11, n.uniform(3.0, 10.0), n.uniform(0.0, 0.5), n.uniform(1.0, 4.0)};
    const V2 from(n.uniform(-7, 7), n.uniform(5, 11)), to(n.uniform(-7, 7), n.uniform(5, 11));
    std::vector<strategy::Circle> opps;
    const int m = 1 + k % 3;
    for (int i = 0; i < m; ++i) opps.push_back({V2(n.uniform(-7, 7), n.uniform(4, 11)), 0.3});
    const double expected = sampled_closest_point_margin(from, to, opps, th, 4000);
    // Spacing <= 15 m / 4000; the reach's slope a (t - reaction) / v is < 4 * 5 / 3 per metre.
    EXPECT_LE(lane_margin(from, to, opps, th), expected + 0.03) << k;
  }
}

TEST(CornerPlayGeometry, LaneMarginIsNeverBelowThePhysicalInterceptionMargin) {
  // The margin is taken at samples of the lane (and each nearest point), so it is never below
  // the least margin over every point of the lane, and close to it.
  test::Noise n(103);
  const LaneThreat th{0.11, 8.0, 0.1, 2.5};
  double worst = 0.0;
  for (int k = 0; k < 1000; ++k) {
    const V2 from(n.uniform() < 0.5 ? -6.5 : 6.5, 10.5), to(n.uniform(-4, 4), n.uniform(5, 10));
    std::vector<strategy::Circle> opps{{V2(n.uniform(-6, 6), n.uniform(4, 11)), 0.3}};
    const double code = lane_margin(from, to, opps, th);
    const double physical = sampled_interception_margin(from, to, opps, th, 3000);
    EXPECT_GE(code, physical - 2e-3) << k;
    EXPECT_NEAR(code, physical, 0.05) << k;
    if (code < 0.5) worst = std::max(worst, code - physical);
  }
  RecordProperty("lane_margin_optimism_below_0_5_m", std::to_string(worst));
}

// The opponent's reach keeps growing (quadratically) after the ball passes the lane's point
// nearest it while its distance to the lane grows only slowly at first, so it can meet the ball
// later along the lane (found as a bug in the nearest-point model, fixed). Hand-worked: a 10 m pass at 8 m/s along +x, an
// opponent (r 0.3) 1.5 m off the lane at x = 8: lane_margin = 1.5 - 0.41 - 0.5 * 2.5 * 0.9^2 =
// 0.0775, but at x = 8.45 (t = 1.056 s) the gap is sqrt(0.45^2 + 1.5^2) - 0.41 = 1.156 and the
// reach 1.25 * 0.956^2 = 1.143: only 0.013 m. Over random corner passes the closest-point value
// is up to ~0.15 m optimistic at margins below 0.5 m (half the 0.3 m corner_lane_clearance).
TEST(CornerPlayGeometry, LaneMarginIsTheLeastOverTheWholeLane) {
  const LaneThreat th{0.11, 8.0, 0.1, 2.5};
  const std::vector<strategy::Circle> o{{V2(8, 1.5), 0.3}};
  const double physical = sampled_interception_margin(V2(0, 0), V2(10, 0), o, th, 10000);
  EXPECT_NEAR(physical, 0.013, 1e-3);
  EXPECT_NEAR(lane_margin(V2(0, 0), V2(10, 0), o, th), physical, 0.005);  // not the nearest point's 0.0775
}

// ---- corner_lane_margin ----------------------------------------------------------------------

TEST(CornerPlayGeometry, CornerLaneMarginIsTheWorseOfTheSpotAndPoiLanes) {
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
  EXPECT_NEAR(corner_lane_margin(w.s, sp, spot), lane_margin(sp.ball, spot, w.s.opponents, th), 1e-9);
  EXPECT_LT(corner_lane_margin(w.s, sp, spot), -0.41);
}

// ---- best_corner_spot ------------------------------------------------------------------------

namespace {
struct SpotBounds {
  double y_max, x_max, keep;
};
SpotBounds spot_bounds(const World& w) {
  // In front of the goal area, on the field, outside the team-mate distance (2 m + margin).
  return {w.f.half_length() - w.f.goal_area_depth - w.p.robot.radius, w.f.half_width() - w.p.robot.radius,
          kTeammateDistance + w.p.set_play.distance_margin};
}
}  // namespace

TEST(CornerPlayGeometry, BestCornerSpotWithoutOpponentsStaysPut) {
  World w;
  const SetPiece sp = our_corner();
  const V2 nominal = corner_spot(sp, w.p.set_play, w.f);
  EXPECT_NEAR((nominal - V2(1, 8)).norm(), 0.0, 1e-12);
  EXPECT_EQ(best_corner_spot(w.s, sp, nominal, nominal, w.p.set_play.corner_spot_drift_cost), nominal);
  // A current spot close to the nominal one is kept (no wandering) ...
  const V2 near = nominal + V2(0.2, -0.1);
  EXPECT_EQ(best_corner_spot(w.s, sp, nominal, near, w.p.set_play.corner_spot_drift_cost), near);
  // ... one far off it, with nothing to avoid, goes back to the nominal spot.
  const V2 far = nominal + V2(-2.0, 0.0);
  EXPECT_NEAR((best_corner_spot(w.s, sp, nominal, far, w.p.set_play.corner_spot_drift_cost) - nominal).norm(), 0.0, 1e-12);
}

TEST(CornerPlayGeometry, BestCornerSpotLeavesABlockedLane) {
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
        if (m >= w.p.set_play.corner_lane_clearance) nearest_clear = std::min(nearest_clear, std::hypot(dx, dy));
      }
    ASSERT_GT(best_found, w.p.set_play.corner_lane_clearance);
    // The clearance is a soft target traded against the drift (agents.set_play.corner_spot_drift_cost per metre): the
    // chosen spot clears the lane by the clearance less at most what drifting on to the
    // nearest fully clear spot (5 cm scan) would cost, plus half a search cell's diagonal.
    EXPECT_GE(after, w.p.set_play.corner_lane_clearance -
                         w.p.set_play.corner_spot_drift_cost * (nearest_clear - (got - nominal).norm() + w.p.set_play.corner_spot_grid * std::sqrt(0.5)))
        << got.transpose() << " nearest clear spot " << nearest_clear << " m off";
    EXPECT_LE((got - nominal).norm(), w.p.set_play.corner_spot_search + 1e-9);
  }
}

TEST(CornerPlayGeometry, BestCornerSpotStaysInItsRegionAndIsStable) {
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
      } while ((current - nominal).norm() > 2.5 || current.y() > b.y_max || std::abs(current.x()) > b.x_max ||
               (current - sp.ball).norm() < b.keep);
    }
    const V2 got = best_corner_spot(w.s, sp, nominal, current, w.p.set_play.corner_spot_drift_cost);
    EXPECT_LE((got - nominal).norm(), w.p.set_play.corner_spot_search + 1e-9) << k;
    EXPECT_LE(got.y(), b.y_max + 1e-9) << k;
    EXPECT_LE(std::abs(got.x()), b.x_max + 1e-9) << k;
    EXPECT_GE((got - sp.ball).norm(), b.keep - 1e-9) << k;
    // Moving farther off the nominal spot than the current one only for a better lane.
    const double clr = w.p.set_play.corner_lane_clearance;
    if (got != current && (got - nominal).norm() > (current - nominal).norm() + 1e-9) {
      EXPECT_GT(std::min(corner_lane_margin(w.s, sp, got), clr), std::min(corner_lane_margin(w.s, sp, current), clr))
          << k;
    }
    // No wandering: from the chosen spot, the same scene keeps it.
    EXPECT_EQ(best_corner_spot(w.s, sp, nominal, got, w.p.set_play.corner_spot_drift_cost), got) << k;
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

// ---- set_piece_mark_spot ---------------------------------------------------------------------

namespace {
SetPiece their_corner(double side = 1.0) {
  SetPiece sp;
  sp.kind = RefboxCommandKind::Corner;
  sp.ours = false;
  sp.ball = V2(side * 6.5, -10.5);
  return sp;
}
}  // namespace

TEST(CornerPlayGeometry, SetPieceZoneMarkingCoversThePosts) {
  for (const double side : {1.0, -1.0}) {
    World w;
    w.p.defence.set_piece_man_marking = false;
    const SetPiece sp = their_corner(side);
    w.opponent(side * 6.8, -10.6);  // the taker
    w.opponent(1.0, -8.0);          // receivers near our goal: left free in zone marking
    w.opponent(-2.0, -6.0);
    // Near post (the ball's side) first, at the defender distance before the goal: y = -11 + 3.5.
    const V2 a = set_piece_mark_spot(w.s, sp, 0), b = set_piece_mark_spot(w.s, sp, 1);
    EXPECT_NEAR(a.x(), side * 1.2, 1e-12);
    EXPECT_NEAR(a.y(), -7.5, 1e-12);
    EXPECT_NEAR(b.x(), -side * 1.2, 1e-12);
    EXPECT_NEAR(b.y(), -7.5, 1e-12);
  }
}

TEST(CornerPlayGeometry, SetPieceManMarkingGoesGoalSideOfTheNearestReceivers) {
  World w;
  w.p.defence.set_piece_man_marking = true;
  const SetPiece sp = their_corner();
  // Listed far ones first: the order of the list must not matter.
  w.opponent(0.0, 0.0);     // 11 m from our goal: beyond mark_zone, left free
  w.opponent(-2.0, -6.0);   // sqrt(29) = 5.385 m from the goal
  w.opponent(6.8, -10.6);   // the taker (nearest the ball) is kept away by the rule distance
  w.opponent(1.0, -8.0);    // sqrt(10) = 3.162 m
  // 1 m from the receiver towards the goal centre (0, -11).
  const V2 a = set_piece_mark_spot(w.s, sp, 0);
  EXPECT_NEAR(a.x(), 1.0 - 1.0 / std::sqrt(10.0), 1e-12);
  EXPECT_NEAR(a.y(), -8.0 - 3.0 / std::sqrt(10.0), 1e-12);
  const V2 b = set_piece_mark_spot(w.s, sp, 1);
  EXPECT_NEAR(b.x(), -2.0 + 2.0 / std::sqrt(29.0), 1e-12);
  EXPECT_NEAR(b.y(), -6.0 - 5.0 / std::sqrt(29.0), 1e-12);
  // A receiver 0.5 m from the goal centre: halfway, not beyond the goal.
  World c;
  c.p.defence.set_piece_man_marking = true;
  c.opponent(6.8, -10.6);
  c.opponent(0.0, -10.5);
  const V2 q = set_piece_mark_spot(c.s, sp, 0);
  EXPECT_NEAR(q.x(), 0.0, 1e-12);
  EXPECT_NEAR(q.y(), -10.75, 1e-12);
  // Only one receiver: the second defender covers the far post.
  const V2 r = set_piece_mark_spot(c.s, sp, 1);
  EXPECT_NEAR(r.x(), -1.2, 1e-12);
  EXPECT_NEAR(r.y(), -7.5, 1e-12);
}

TEST(CornerPlayGeometry, SetPieceManMarkingLeavesTheTakerAndFarOpponents) {
  World w;
  w.p.defence.set_piece_man_marking = true;
  const SetPiece sp = their_corner(-1.0);
  w.opponent(-6.8, -10.6);  // the taker, 6.8 m from our goal (inside mark_zone) but never marked
  w.opponent(3.0, -2.5);    // 9.0 m from the goal: outside the 8 m zone
  const V2 a = set_piece_mark_spot(w.s, sp, 0), b = set_piece_mark_spot(w.s, sp, 1);
  EXPECT_NEAR(a.x(), -1.2, 1e-12);  // the ball on the left: near post is x < 0
  EXPECT_NEAR(a.y(), -7.5, 1e-12);
  EXPECT_NEAR(b.x(), 1.2, 1e-12);
  EXPECT_NEAR(b.y(), -7.5, 1e-12);
}

TEST(CornerPlayGeometry, SetPieceManMarkingRandomScenes) {
  // Against a brute-force reading of the rule: drop the opponent nearest the ball, keep those
  // within mark_zone of our goal, sort by distance to it; defender k marks the k-th.
  test::Noise n(105);
  for (int k = 0; k < 1000; ++k) {
    World w;
    w.p.defence.set_piece_man_marking = true;
    SetPiece sp;
    sp.kind = k % 2 ? RefboxCommandKind::Corner : RefboxCommandKind::Freekick;
    sp.ours = false;
    sp.ball = sp.kind == RefboxCommandKind::Corner ? V2(k % 4 < 2 ? 6.5 : -6.5, -10.5)
                                                   : V2(n.uniform(-6, 6), n.uniform(-10, 0));
    const int m = 1 + k % 5;
    for (int i = 0; i < m; ++i) w.opponent(n.uniform(-6.5, 6.5), n.uniform(-10.7, 0.0));
    const V2 goal(0, -11);
    std::size_t taker = 0;
    for (std::size_t i = 1; i < w.s.opponents.size(); ++i)
      if ((w.s.opponents[i].centre - sp.ball).norm() < (w.s.opponents[taker].centre - sp.ball).norm()) taker = i;
    std::vector<double> dists;
    std::vector<V2> marked;
    for (std::size_t i = 0; i < w.s.opponents.size(); ++i)
      if (i != taker && (w.s.opponents[i].centre - goal).norm() <= 8.0) marked.push_back(w.s.opponents[i].centre);
    std::sort(marked.begin(), marked.end(),
              [&](const V2& a, const V2& b) { return (a - goal).norm() < (b - goal).norm(); });
    for (int d = 0; d < 2; ++d) {
      const V2 got = set_piece_mark_spot(w.s, sp, d);
      if (d < static_cast<int>(marked.size())) {
        const V2 o = marked[d];
        const double to_goal = (goal - o).norm();
        // On the segment opponent -> goal centre, min(1 m, half of it) from the opponent.
        EXPECT_NEAR((got - o).norm(), std::min(1.0, 0.5 * to_goal), 1e-9) << k;
        EXPECT_NEAR((got - o).norm() + (goal - got).norm(), to_goal, 1e-9) << k;
      } else {
        const double near_side = sp.ball.x() >= 0.0 ? 1.0 : -1.0;
        EXPECT_NEAR(got.x(), (d == 0 ? 1.0 : -1.0) * near_side * 1.2, 1e-12) << k;
        EXPECT_NEAR(got.y(), -7.5, 1e-12) << k;
      }
    }
  }
}

// ---- separate_targets ------------------------------------------------------------------------

TEST(CornerPlayGeometry, SeparateTargetsHandWorkedCases) {
  const V2 ball(0, 0), bounds(7, 11);
  {
    // Both on the 3 m keep circle at the same spot: the second slides along the circle until
    // the chord is 1 m (angle 2 asin(1/6) = 0.3346 rad), to within a search step (0.1 m of arc).
    std::vector<V2> t{V2(3, 0), V2(3, 0)};
    const bool mv[] = {true, true};
    separate_targets(t, mv, ball, 3.0, 1.0, bounds);
    EXPECT_EQ(t[0], V2(3, 0));
    EXPECT_NEAR(t[1].norm(), 3.0, 1e-12);
    EXPECT_GE((t[1] - t[0]).norm(), 1.0);
    EXPECT_LT((t[1] - t[0]).norm(), 1.1);
  }
  {
    // Off the circle (6 m from the ball): sideways, perpendicular to the ball's direction
    // (here along x); |dx| >= sqrt(1 - 0.2^2) = 0.9798.
    std::vector<V2> t{V2(0, -6), V2(0, -6.2)};
    const bool mv[] = {true, true};
    separate_targets(t, mv, ball, 3.0, 1.0, bounds);
    EXPECT_EQ(t[0], V2(0, -6));
    EXPECT_NEAR(t[1].y(), -6.2, 1e-12);
    EXPECT_GE(std::abs(t[1].x()), 0.9798);
    EXPECT_LT(std::abs(t[1].x()), 0.9798 + 0.1);
  }
  {
    // Near the touch line |x| <= 1.5: the outward side is out of bounds, it goes inwards.
    std::vector<V2> t{V2(1.0, -6), V2(1.0, -6)};
    const bool mv[] = {true, true};
    separate_targets(t, mv, ball, 3.0, 1.0, V2(1.5, 11));
    EXPECT_LT(t[1].x(), 1.0);
    EXPECT_LE(std::abs(t[1].x()), 1.5);
    EXPECT_GE((t[1] - t[0]).norm(), 1.0);
  }
  {
    // Immovable targets stay where they are, even when crowded; the movable one gives way to
    // an earlier immovable one.
    std::vector<V2> t{V2(0, -6), V2(0.2, -6), V2(0.1, -6)};
    const bool mv[] = {true, false, true};
    separate_targets(t, mv, ball, 3.0, 1.0, bounds);
    EXPECT_EQ(t[1], V2(0.2, -6));
    EXPECT_GE((t[2] - t[0]).norm(), 1.0);
    EXPECT_GE((t[2] - t[1]).norm(), 1.0);
  }
  {
    // Already apart: nothing moves.
    std::vector<V2> t{V2(0, -6), V2(2, -6), V2(3, 0), V2(0, 3)};
    const std::vector<V2> before = t;
    const bool mv[] = {true, true, true, true};
    separate_targets(t, mv, ball, 3.0, 1.0, bounds);
    EXPECT_EQ(t, before);
  }
}

namespace {
bool free_point(const V2& q, const std::vector<V2>& earlier, double sep, const V2& bounds) {
  if (std::abs(q.x()) > bounds.x() || std::abs(q.y()) > bounds.y()) return false;
  for (const V2& e : earlier)
    if ((e - q).norm() < sep) return false;
  return true;
}
}  // namespace

TEST(CornerPlayGeometry, SeparateTargetsRandomScenes) {
  // Up to four targets near the ball (at most three earlier ones, each blocking at most ~2.1
  // separations of the 12-separation search path: a free place exists unless the touch line
  // cuts the path), clustered so that they often collide.
  test::Noise n(106);
  const V2 bounds(7, 11);
  int moved_total = 0, unsolved = 0;
  for (int k = 0; k < 1000; ++k) {
    const V2 ball(n.uniform(-1, 1), n.uniform(-1, 1));
    const double keep = n.uniform(2.0, 3.5), sep = n.uniform(0.3, 0.8);
    const int m = 2 + k % 3;
    std::vector<V2> t;
    bool mv[4];
    for (int i = 0; i < m; ++i) {
      V2 q;
      const double r = n.uniform();
      if (i > 0 && r < 0.5) {
        q = t[static_cast<std::size_t>(n.uniform() * i)] + V2(n.uniform(-sep, sep), n.uniform(-sep, sep));
      } else if (r < 0.75) {
        const double a = n.uniform(-std::numbers::pi, std::numbers::pi);
        q = ball + keep * V2(std::cos(a), std::sin(a));
      } else {
        q = V2(n.uniform(-2, 2), n.uniform(-2, 2));
      }
      t.push_back(q);
      mv[i] = n.uniform() < 0.8;
    }
    const std::vector<V2> before = t;
    separate_targets(t, std::span<const bool>(mv, static_cast<std::size_t>(m)), ball, keep, sep, bounds);
    EXPECT_EQ(t[0], before[0]) << k;
    for (int i = 1; i < m; ++i) {
      const std::vector<V2> earlier(t.begin(), t.begin() + i);
      if (!mv[i]) {
        EXPECT_EQ(t[i], before[i]) << k;
        continue;
      }
      if (free_point(before[i], earlier, sep, bounds)) {
        EXPECT_EQ(t[i], before[i]) << k << " " << i;  // already free: untouched
        continue;
      }
      // The search path on either side, every 1% of sep: along the keep circle when the
      // target was on it (within half a separation), else sideways.
      const V2 rel = before[i] - ball;
      const bool on_circle = std::abs(rel.norm() - keep) < 0.5 * sep;
      const double h = 0.01 * sep, step = 0.1 * sep;
      std::vector<V2> path_plus, path_minus;
      const double a0 = std::atan2(rel.y(), rel.x());
      const V2 dir = rel.normalized(), side(-dir.y(), dir.x());
      for (double s = h; s <= 6.0 * sep; s += h) {
        if (on_circle) {
          path_plus.push_back(ball + keep * V2(std::cos(a0 + s / keep), std::sin(a0 + s / keep)));
          path_minus.push_back(ball + keep * V2(std::cos(a0 - s / keep), std::sin(a0 - s / keep)));
        } else {
          path_plus.push_back(before[i] + s * side);
          path_minus.push_back(before[i] - s * side);
        }
      }
      // The longest free stretch of the path nearer than `upto`, on either side.
      const auto longest_free = [&](double upto) {
        double longest = 0.0;
        for (const auto* path : {&path_plus, &path_minus}) {
          int run = 0;
          for (std::size_t j = 0; j < path->size() && h * static_cast<double>(j + 1) <= upto; ++j) {
            run = free_point((*path)[j], earlier, sep, bounds) ? run + 1 : 0;
            longest = std::max(longest, (run - 1) * h);
          }
        }
        return longest;
      };
      if (t[i] == before[i]) {
        // Left in conflict: only when the whole search path has no free stretch a step wide.
        ++unsolved;
        EXPECT_LT(longest_free(kInf), step + h) << k << " " << i;
        continue;
      }
      ++moved_total;
      EXPECT_TRUE(free_point(t[i], earlier, sep, bounds)) << k << " " << i;
      double offset = 0.0;
      if (on_circle) {
        EXPECT_NEAR((t[i] - ball).norm(), keep, 1e-9) << k;
        const V2 now = t[i] - ball;
        offset = keep * std::abs(std::atan2(rel.x() * now.y() - rel.y() * now.x(), rel.dot(now)));
      } else {
        EXPECT_NEAR((t[i] - before[i]).dot(dir), 0.0, 1e-9) << k;
        offset = std::abs((t[i] - before[i]).dot(side));
      }
      EXPECT_LE(offset, 6.0 * sep + 1e-9) << k;
      // The nearest free place: no free stretch a search step wide lies entirely nearer than
      // the chosen place less a step, on either side (it would hold a nearer search point).
      EXPECT_LT(longest_free(offset - step), step + h) << k << " " << i << " moved " << offset;
    }
  }
  EXPECT_GT(moved_total, 200);  // the scenes do collide
  EXPECT_LT(unsolved, moved_total / 20);  // and nearly always a free place exists
  RecordProperty("moved", moved_total);
  RecordProperty("unsolved", unsolved);
}

// ---- brake_for_obstacles ---------------------------------------------------------------------

TEST(CornerPlayGeometry, BrakeForObstaclesHandWorked) {
  const std::vector<strategy::Circle> o{{V2(2, 0), 0.3}};
  // Room 2 - 0.3 - 0.3 - 0.05 = 1.35 m: closing at most sqrt(2 * 2.5 * 1.35) = 2.598 m/s.
  const V2 fast = brake_for_obstacles(V2(4, 1), V2(0, 0), o, 0.3, 0.05, 2.5);
  EXPECT_NEAR(fast.x(), std::sqrt(6.75), 1e-12);
  EXPECT_NEAR(fast.y(), 1.0, 1e-12);
  EXPECT_EQ(brake_for_obstacles(V2(2, 1), V2(0, 0), o, 0.3, 0.05, 2.5), V2(2, 1));   // slow enough
  EXPECT_EQ(brake_for_obstacles(V2(-3, 1), V2(0, 0), o, 0.3, 0.05, 2.5), V2(-3, 1)); // moving away
  // In contact: no closing at all, sliding past is still allowed.
  const std::vector<strategy::Circle> touching{{V2(0.5, 0), 0.3}};
  const V2 stop = brake_for_obstacles(V2(4, 1), V2(0, 0), touching, 0.3, 0.05, 2.5);
  EXPECT_NEAR(stop.x(), 0.0, 1e-12);
  EXPECT_NEAR(stop.y(), 1.0, 1e-12);
}

TEST(CornerPlayGeometry, BrakeForOneObstacleRandom) {
  test::Noise n(107);
  for (int k = 0; k < 1000; ++k) {
    const V2 self(n.uniform(-5, 5), n.uniform(-5, 5));
    const double a = n.uniform(-std::numbers::pi, std::numbers::pi), dist = n.uniform(0.1, 5.0);
    const std::vector<strategy::Circle> o{{self + dist * V2(std::cos(a), std::sin(a)), n.uniform(0.2, 0.4)}};
    const V2 v(n.uniform(-5, 5), n.uniform(-5, 5));
    const double radius = 0.3, gap = n.uniform(0.0, 0.1), amax = n.uniform(1.0, 4.0);
    const V2 out = brake_for_obstacles(v, self, o, radius, gap, amax);
    const V2 u(std::cos(a), std::sin(a));
    const double allowed = std::sqrt(2.0 * amax * std::max(0.0, dist - o[0].radius - radius - gap));
    EXPECT_LE(out.norm(), v.norm() + 1e-12) << k;
    EXPECT_LE(out.dot(u), allowed + 1e-9) << k;
    // The sideways component is untouched; so is everything when not closing too fast.
    EXPECT_NEAR((out - out.dot(u) * u - (v - v.dot(u) * u)).norm(), 0.0, 1e-9) << k;
    if (v.dot(u) <= allowed) {
      EXPECT_NEAR((out - v).norm(), 0.0, 1e-12) << k;
    } else {
      EXPECT_NEAR(out.dot(u), allowed, 1e-9) << k;  // braked to the limit, no further
    }
  }
}

TEST(CornerPlayGeometry, BrakeForObstaclesWithinAQuarterTurnRandom) {
  // Several obstacles whose directions lie within 90 degrees of each other: every closing
  // component within its stopping limit, the speed never increased.
  test::Noise n(108);
  for (int k = 0; k < 1000; ++k) {
    const V2 self(n.uniform(-5, 5), n.uniform(-5, 5));
    const double a0 = n.uniform(-std::numbers::pi, std::numbers::pi);
    std::vector<strategy::Circle> o;
    std::vector<V2> dirs;
    std::vector<double> dists;
    const int m = 1 + k % 4;
    for (int i = 0; i < m; ++i) {
      const double a = a0 + n.uniform(0.0, 0.5 * std::numbers::pi), d = n.uniform(0.4, 4.0);
      dirs.emplace_back(std::cos(a), std::sin(a));
      dists.push_back(d);
      o.push_back({self + d * dirs.back(), 0.3});
    }
    const V2 v(n.uniform(-5, 5), n.uniform(-5, 5));
    const V2 out = brake_for_obstacles(v, self, o, 0.3, 0.05, 2.5);
    EXPECT_LE(out.norm(), v.norm() + 1e-12) << k;
    for (int i = 0; i < m; ++i)
      EXPECT_LE(out.dot(dirs[i]), std::sqrt(2.0 * 2.5 * std::max(0.0, dists[i] - 0.65)) + 1e-9) << k << " " << i;
  }
}

// The plain definition: every obstacle's limit kept, the passes repeated until none cuts.
V2 brake_keeping_every_limit(const V2& v, const V2& self, const std::vector<strategy::Circle>& obstacles,
                             double radius, double gap, double amax, const std::vector<V2>& velocities) {
  std::vector<std::pair<V2, double>> limits;
  for (std::size_t k = 0; k < obstacles.size(); ++k) {
    const V2 d = obstacles[k].centre - self;
    const double dist = d.norm();
    if (dist <= 0.0) continue;
    const V2 u = d / dist;
    double room = std::max(0.0, dist - obstacles[k].radius - radius - gap);
    const double receding = k < velocities.size() ? velocities[k].dot(u) : 0.0;
    // One moving away counts by the room it still takes braking (agents/motion.cpp).
    if (receding > 0.0 && amax > 0.0) room += receding * receding / (2.0 * amax);
    limits.emplace_back(u, std::max(0.0, std::sqrt(2.0 * amax * room) + std::min(receding, 0.0)));
  }
  V2 out = v;
  for (int pass = 0; pass < 8; ++pass) {
    bool cut = false;
    for (const auto& [u, allowed] : limits) {
      const double closing = out.dot(u);
      if (closing <= 0.0) continue;
      if (closing > allowed + 1e-9) {
        out -= (closing - allowed) * u;
        cut = true;
      }
    }
    if (!cut) return out;
  }
  for (const auto& [u, allowed] : limits)
    if (out.dot(u) > allowed + 1e-9) return V2::Zero();
  return out;
}

TEST(CornerPlayGeometry, BrakeForObstaclesLeavesOutOnlyLimitsThatCannotCut) {
  // Far obstacles, whose limit allows more than the robot's speed, are left out: the result is
  // the same, bit for bit, as keeping every limit, near and far, moving and still, at rest too.
  test::Noise n(110);
  int braked = 0;
  for (int k = 0; k < 3000; ++k) {
    const V2 self(n.uniform(-5, 5), n.uniform(-5, 5));
    std::vector<strategy::Circle> o;
    std::vector<V2> vel;
    const int m = 1 + k % 10;
    for (int i = 0; i < m; ++i) {
      o.push_back({self + V2(n.uniform(-6, 6), n.uniform(-6, 6)), n.uniform(0.1, 0.4)});
      vel.push_back(k % 3 == 0 ? V2(V2::Zero()) : V2(n.uniform(-3, 3), n.uniform(-3, 3)));
    }
    const V2 v = k % 17 == 0 ? V2(V2::Zero()) : V2(n.uniform(-5, 5), n.uniform(-5, 5));
    const double amax = k % 11 == 0 ? 0.0 : n.uniform(1.0, 4.0);
    const V2 a = brake_for_obstacles(v, self, o, 0.3, 0.05, amax, vel);
    const V2 b = brake_keeping_every_limit(v, self, o, 0.3, 0.05, amax, vel);
    EXPECT_EQ(a.x(), b.x()) << k;
    EXPECT_EQ(a.y(), b.y()) << k;
    braked += a != v;
  }
  EXPECT_GT(braked, 300);  // the cases do brake
}

TEST(CornerPlayGeometry, BrakeForObstaclesNeverSpeedsUpRandom) {
  test::Noise n(109);
  for (int k = 0; k < 1000; ++k) {
    std::vector<strategy::Circle> o;
    const int m = 1 + k % 5;
    for (int i = 0; i < m; ++i) o.push_back({V2(n.uniform(-2, 2), n.uniform(-2, 2)), 0.3});
    const V2 v(n.uniform(-5, 5), n.uniform(-5, 5));
    EXPECT_LE(brake_for_obstacles(v, V2(0, 0), o, 0.3, 0.05, 2.5).norm(), v.norm() + 1e-12) << k;
  }
}

// Cutting the closing component towards one obstacle can raise the one towards another when
// they lie more than 90 degrees apart (a single pass had that bug, now fixed by repeating the
// passes). Wedged between two robots in contact at +-60 degrees and driving straight between
// them at 1 m/s, the robot must stop closing on both: (0, 0) or a velocity away from both.
TEST(CornerPlayGeometry, BrakeForObstaclesHoldsForEveryObstacleOfAWedge) {
  const double c = 0.5, s = std::sqrt(3.0) / 2.0;
  const V2 ua(c, s), ub(c, -s);
  const double contact = 0.3 + 0.3 + 0.05;  // room 0 to both
  const std::vector<strategy::Circle> o{{contact * ua, 0.3}, {contact * ub, 0.3}};
  const V2 out = brake_for_obstacles(V2(1, 0), V2(0, 0), o, 0.3, 0.05, 2.5);
  EXPECT_LE(out.dot(ua), 1e-9) << out.transpose();  // fails: 0.375
  EXPECT_LE(out.dot(ub), 1e-9) << out.transpose();
}

// Moving obstacles: the limit is on the closing speed, never a drive towards one coming at us.
TEST(CornerPlayGeometry, BrakeForMovingObstaclesHandWorked) {
  const std::vector<strategy::Circle> o{{V2(2, 0), 0.3}};
  // Room 1.35 m: 2.598 m/s of closing. Moving away at 1 m/s, it could brake to a stop in
  // 1 / (2 * 2.5) = 0.2 m more: room 1.55 m, sqrt(2 * 2.5 * 1.55) = 2.784 m/s (not 2.598 + 1).
  const std::vector<V2> away{V2(1, 0.7)};
  EXPECT_NEAR(brake_for_obstacles(V2(4, 1), V2(0, 0), o, 0.3, 0.05, 2.5, away).x(), std::sqrt(7.75), 1e-12);
  // Coming at us at 2 m/s: 0.598 m/s; at 3 m/s: not at all (it is not pushed back, though).
  const std::vector<V2> coming{V2(-2, 0)}, fast{V2(-3, 0)};
  EXPECT_NEAR(brake_for_obstacles(V2(4, 1), V2(0, 0), o, 0.3, 0.05, 2.5, coming).x(), std::sqrt(6.75) - 2.0, 1e-12);
  EXPECT_NEAR(brake_for_obstacles(V2(4, 1), V2(0, 0), o, 0.3, 0.05, 2.5, fast).x(), 0.0, 1e-12);
  EXPECT_EQ(brake_for_obstacles(V2(-1, 1), V2(0, 0), o, 0.3, 0.05, 2.5, fast), V2(-1, 1));
  // An obstacle beyond the velocities given stands still (the set-piece zone appended last).
  const std::vector<strategy::Circle> two{{V2(2, 0), 0.3}, {V2(0, 2), 0.3}};
  const V2 out = brake_for_obstacles(V2(0, 4), V2(0, 0), two, 0.3, 0.05, 2.5, away);
  EXPECT_NEAR(out.y(), std::sqrt(6.75), 1e-12);
}

TEST(CornerPlayGeometry, BrakeForMovingObstaclesRandom) {
  test::Noise n(110);
  for (int k = 0; k < 1000; ++k) {
    std::vector<strategy::Circle> o;
    std::vector<V2> w;
    const int m = 1 + k % 3;
    for (int i = 0; i < m; ++i) {
      const double a = n.uniform(-0.25 * std::numbers::pi, 0.25 * std::numbers::pi);  // within a quarter turn
      o.push_back({n.uniform(0.7, 4.0) * V2(std::cos(a), std::sin(a)), 0.3});
      w.emplace_back(n.uniform(-3, 3), n.uniform(-3, 3));
    }
    const V2 v(n.uniform(-5, 5), n.uniform(-5, 5));
    const V2 out = brake_for_obstacles(v, V2(0, 0), o, 0.3, 0.05, 2.5, w);
    EXPECT_LE(out.norm(), v.norm() + 1e-12) << k;
    for (int i = 0; i < m; ++i) {
      const double dist = o[i].centre.norm();
      const V2 u = o[i].centre / dist;
      // Two robots braking at 2.5 m/s^2 stay apart: v^2 / 2a <= room + w^2 / 2a when it moves away.
      const double w_away = std::max(0.0, w[i].dot(u)), w_coming = std::min(0.0, w[i].dot(u));
      const double allowed = std::max(0.0, std::sqrt(2.0 * 2.5 * std::max(0.0, dist - 0.65) + w_away * w_away) + w_coming);
      EXPECT_LE(out.dot(u), allowed + 1e-9) << k << " " << i;
    }
  }
}

// ---- sub_target near zone edges --------------------------------------------------------------

TEST(CornerPlayGeometry, SubTargetNearAZoneEdgeNeedsNoDetour) {
  // Obstacle at (4, 0), radius 0.3, inflated by 0.45: zone radius 0.75. The straight path from
  // the origin runs through its centre.
  const std::vector<strategy::Circle> o{{V2(4, 0), 0.3}};
  const double inflate = 0.45, r = 0.75;
  // A target 5 cm beyond the zone's far edge: on the edge, no detour.
  EXPECT_EQ(sub_target(V2(0, 0), V2(4 + r + 0.05, 0), o, inflate), V2(4 + r + 0.05, 0));
  // 0.5 m beyond it: a detour beside the obstacle, just outside its zone.
  const V2 via = sub_target(V2(0, 0), V2(4 + r + 0.5, 0), o, inflate);
  EXPECT_NE(via, V2(4 + r + 0.5, 0));
  EXPECT_GT((via - o[0].centre).norm(), r);
  EXPECT_NEAR(via.x(), 4.0, 1e-12);  // beside the centre, across the path
  // From inside the zone towards a target on its edge: no escape manoeuvre either.
  EXPECT_EQ(sub_target(V2(4.5, 0.1), V2(4, r + 0.05), o, inflate), V2(4, r + 0.05));
}

TEST(CornerPlayGeometry, SubTargetNearAZoneEdgeRandom) {
  test::Noise n(110);
  for (int k = 0; k < 1000; ++k) {
    const V2 c(n.uniform(-5, 5), n.uniform(-5, 5));
    const double inflate = n.uniform(0.3, 0.6), radius = n.uniform(0.2, 0.4), r = radius + inflate;
    const std::vector<strategy::Circle> o{{c, radius}};
    const double a = n.uniform(-std::numbers::pi, std::numbers::pi);
    // A target inside the zone or within 0.1 m outside its edge (strictly: 0.0999).
    const V2 to = c + n.uniform(0.0, r + 0.0999) * V2(std::cos(a), std::sin(a));
    // From anywhere (outside or inside the zone).
    const double b = n.uniform(-std::numbers::pi, std::numbers::pi);
    const V2 from = c + n.uniform(0.05, 6.0) * V2(std::cos(b), std::sin(b));
    EXPECT_EQ(sub_target(from, to, o, inflate), to) << k;
    // Control: the target well beyond the edge behind the obstacle, the robot outside in front
    // of it on the same line: a detour.
    const V2 far_to = c + (r + n.uniform(0.2, 2.0)) * V2(std::cos(a), std::sin(a));
    const V2 far_from = c - (r + n.uniform(0.2, 4.0)) * V2(std::cos(a), std::sin(a));
    const V2 via = sub_target(far_from, far_to, o, inflate);
    EXPECT_NE(via, far_to) << k;
    EXPECT_GT((via - c).norm(), r) << k;
  }
}

// ---- receiver_freedom ------------------------------------------------------------------------

TEST(CornerPlayGeometry, ReceiverFreedomHandWorked) {
  World w;
  // A receiver at (0, 5) served from (0, 9), facing the goal already: no turn needed; an opponent
  // 4 m away: gap 4 - 0.3 - 0.3 = 3.4 m at 5 m/s = 0.68 s of the 1 s wanted.
  EXPECT_EQ(receiver_freedom(w.s, V2(0, 9), V2(0, 5)), 1.0);  // no opponents
  w.opponent(4, 5);
  EXPECT_NEAR(receiver_freedom(w.s, V2(0, 9), V2(0, 5)), 0.68, 1e-12);
  // Served from the side (5, 5): a quarter turn at 2.5 rad/s = 0.6283 s; the opponent at (0, 0),
  // gap 4.4 m = 0.88 s: 0.88 - 0.6283 = 0.2517.
  w.s.opponents.clear();
  w.opponent(0, 0);
  EXPECT_NEAR(receiver_freedom(w.s, V2(5, 5), V2(0, 5)), 0.88 - 0.5 * std::numbers::pi / 2.5, 1e-12);
  // An opponent next to the receiver: no time at all.
  w.s.opponents.clear();
  w.opponent(0.55, 5);
  EXPECT_EQ(receiver_freedom(w.s, V2(0, 9), V2(0, 5)), 0.0);
  // The check off (pass_pressure_time = 0): always free.
  w.p.skill_selector.pass_pressure_time = 0.0;
  EXPECT_EQ(receiver_freedom(w.s, V2(0, 9), V2(0, 5)), 1.0);
}

TEST(CornerPlayGeometry, ReceiverFreedomIgnoresTheKeeperInItsGoalArea) {
  World w;
  // Receiver (0.5, 9) served along its line to the goal (no turn).
  const V2 rec(0.5, 9.0), from = rec + 0.5 * (V2(0, 11) - rec);
  w.opponent(0.5, 10.6);  // the keeper inside the goal area (y > 10.25, |x| < 1.95)
  EXPECT_NEAR(receiver_freedom(w.s, from, rec), 1.0, 1e-12);
  // The same robot just in front of the goal area counts: gap 1.2 - 0.6 = 0.6 m = 0.12 s.
  w.s.opponents.clear();
  w.opponent(0.5, 10.2);
  EXPECT_NEAR(receiver_freedom(w.s, from, rec), 0.12, 1e-9);
  // Beside the goal area (|x| > 1.95) at the keeper's depth it counts too.
  w.s.opponents.clear();
  w.opponent(2.1, 10.6);
  EXPECT_LT(receiver_freedom(w.s, from, V2(2.1, 9.2)), 1.0);
}

TEST(CornerPlayGeometry, ReceiverFreedomIsMonotoneInTheOpponentsDistance) {
  test::Noise n(111);
  for (int k = 0; k < 1000; ++k) {
    World w;
    const V2 rec(n.uniform(-6, 6), n.uniform(-8, 8)), from(n.uniform(-6, 6), n.uniform(-10, 10));
    const double a = n.uniform(-std::numbers::pi, std::numbers::pi);
    const V2 dir(std::cos(a), std::sin(a));
    double last = -1.0;
    for (double d = 0.0; d <= 10.0; d += 0.5) {
      w.s.opponents.clear();
      w.opponent(rec.x() + d * dir.x(), std::min(rec.y() + d * dir.y(), 10.0));  // never in the goal area
      const double f = receiver_freedom(w.s, from, rec);
      EXPECT_GE(f, 0.0);
      EXPECT_LE(f, 1.0);
      if (d <= 0.6) {
        EXPECT_EQ(f, 0.0) << k;  // in contact
      }
      if (rec.y() + d * dir.y() <= 10.0) {
        EXPECT_GE(f, last - 1e-12) << k << " at " << d;
        last = f;
      }
    }
  }
}

// ---- WorldModel: the placed ball and the own pose over the latency ---------------------------

namespace {
WorldModel make_wm(Team team, int id) {
  return WorldModel(team, id, WorldModelParams{}, ModelParams{}, RobotBelief{});
}
Observation seen(Team team, int id, double t, Pose self) {
  Observation o;
  o.t_capture = t;
  o.team = team;
  o.id = id;
  o.self = self;
  return o;
}
}  // namespace

TEST(CornerPlayGeometry, BallPlacedIsExactAndOlderSightingsAreStale) {
  WorldModel wm = make_wm(Team::Home, 2);
  const double dt = 1.0 / 68.0;
  double t = 0.0;
  // The ball rolls along +x at 2 m/s before the placement.
  for (int k = 0; k < 20; ++k, t += dt) {
    Observation o = seen(Team::Home, 2, t, Pose{0, 0, 0});
    o.ball_seen = true;
    o.ball = {2.0 * t, 1.0};
    wm.on_observation(o);
  }
  wm.update(t);
  ASSERT_TRUE(wm.ball().valid);
  ASSERT_GT(wm.ball().vel.x(), 1.0);
  const double t_place = t + 0.05;
  const V2 placed(6.5, 10.5);
  wm.ball_placed(t_place, placed);
  wm.update(t_place);
  ASSERT_TRUE(wm.ball().valid);
  EXPECT_EQ(wm.ball().pos, placed);
  EXPECT_EQ(wm.ball().vel, V2::Zero());
  // A sighting captured before the placement (delivered late) does not move it ...
  Observation late = seen(Team::Home, 2, t_place - 0.02, Pose{0, 0, 0});
  late.ball_seen = true;
  late.ball = {2.0 * (t_place - 0.02), 1.0};
  wm.on_observation(late);
  wm.update(t_place + 0.1);
  ASSERT_TRUE(wm.ball().valid);
  EXPECT_EQ(wm.ball().pos, placed);
  EXPECT_EQ(wm.ball().vel, V2::Zero());
  // ... one captured after it does: the ball seen 10 cm further along x.
  Observation fresh = seen(Team::Home, 2, t_place + 0.12, Pose{6.0, 9.5, 0});  // near: small sigma
  fresh.ball_seen = true;
  fresh.ball = {placed.x() + 0.1, placed.y()};
  wm.on_observation(fresh);
  wm.update(t_place + 0.12);
  ASSERT_TRUE(wm.ball().valid);
  EXPECT_GT(wm.ball().pos.x(), placed.x() + 0.01);
  EXPECT_LE(wm.ball().pos.x(), placed.x() + 0.1 + 1e-9);
}

TEST(CornerPlayGeometry, BallPlacedInTheAwayTeamsFrame) {
  // The position is given in the team frame: the away team's belief is exactly that point.
  WorldModel wm = make_wm(Team::Away, 3);
  wm.on_observation(seen(Team::Away, 3, 0.0, Pose{1, 1, 0}));
  wm.ball_placed(0.1, V2(-6.5, 10.5));
  wm.update(0.3);
  ASSERT_TRUE(wm.ball().valid);
  EXPECT_EQ(wm.ball().pos, V2(-6.5, 10.5));
  EXPECT_EQ(wm.ball().vel, V2::Zero());
}

TEST(CornerPlayGeometry, OwnPoseIsBroughtForwardOverTheLatency) {
  WorldModel wm = make_wm(Team::Home, 2);
  Observation o = seen(Team::Home, 2, 1.0, Pose{1.0, 2.0, 0.3});
  o.self_velocity = {0.5, -1.0};
  o.self_omega = 0.4;
  wm.on_observation(o);
  wm.update(1.1);
  EXPECT_NEAR(wm.self_pos().x(), 1.05, 1e-12);
  EXPECT_NEAR(wm.self_pos().y(), 1.9, 1e-12);
  EXPECT_NEAR(wm.self_theta(), 0.34, 1e-12);
  EXPECT_NEAR((wm.teammates()[1].pos - wm.self_pos()).norm(), 0.0, 1e-12);
  // From the observation each time, not accumulated over updates: 0.25 s after it.
  wm.update(1.25);
  EXPECT_NEAR(wm.self_pos().x(), 1.125, 1e-12);
  EXPECT_NEAR(wm.self_pos().y(), 1.75, 1e-12);
  EXPECT_NEAR(wm.self_vel().x(), 0.5, 1e-12);  // the velocity itself is as observed
  // A new observation starts again from its own pose.
  wm.on_observation(seen(Team::Home, 2, 1.3, Pose{3.0, 3.0, 0.0}));
  wm.update(1.3);
  EXPECT_NEAR((wm.self_pos() - V2(3, 3)).norm(), 0.0, 1e-12);
}

TEST(CornerPlayGeometry, OwnPoseLatencyInTheAwayTeamsFrame) {
  WorldModel wm = make_wm(Team::Away, 4);
  Observation o = seen(Team::Away, 4, 2.0, Pose{1.0, 2.0, 0.0});
  o.self_velocity = {0.5, -1.0};
  wm.on_observation(o);
  wm.update(2.1);
  // Team frame = global rotated by pi: (-1, -2) moving (-0.5, 1).
  EXPECT_NEAR(wm.self_pos().x(), -1.05, 1e-12);
  EXPECT_NEAR(wm.self_pos().y(), -1.9, 1e-12);
}

TEST(CornerPlayGeometry, OwnPoseLatencyRandom) {
  test::Noise n(112);
  for (int k = 0; k < 1000; ++k) {
    const Team team = k % 2 ? Team::Home : Team::Away;
    WorldModel wm = make_wm(team, 1 + k % kRobotsPerTeam);
    const double t0 = n.uniform(0, 100), lag = n.uniform(0.0, 0.5);
    const Pose pose{n.uniform(-7, 7), n.uniform(-11, 11), n.uniform(-3, 3)};
    Observation o = seen(team, 1 + k % kRobotsPerTeam, t0, pose);
    o.self_velocity = {n.uniform(-4, 4), n.uniform(-4, 4)};
    wm.on_observation(o);
    wm.update(t0 + lag);
    const double sign = team == Team::Home ? 1.0 : -1.0;
    const V2 expected = sign * V2(pose.x + o.self_velocity.x * lag, pose.y + o.self_velocity.y * lag);
    EXPECT_NEAR((wm.self_pos() - expected).norm(), 0.0, 1e-9) << k;
  }
}

// The search's pruning and order are a speed-up only: the definition — every grid point within
// the search radius, in front of the goal area, on the field and outside the keep distance, row
// by row, a point replacing the best only when strictly better, the current spot first with its
// bonus — picks the same spot, over many random defences (a second method, no pruning).
TEST(CornerPlayGeometry, BestCornerSpotIsTheFullScansChoice) {
  test::Noise n(606);
  int moved = 0;
  for (int k = 0; k < 300; ++k) {
    World w;
    const SetPiece sp = our_corner(k % 2 ? 1.0 : -1.0);
    const V2 nominal = corner_spot(sp, w.p.set_play, w.f);
    const int opponents = 1 + k % 5;
    for (int o = 0; o < opponents; ++o) w.opponent(n.uniform(-3.0, 6.5) * (k % 2 ? 1.0 : -1.0), n.uniform(5.0, 10.5));
    const V2 current = nominal + V2(n.uniform(-1, 1), n.uniform(-1, 1));
    const SpotBounds b = spot_bounds(w);
    const double clearance = w.p.set_play.corner_lane_clearance;
    const auto score = [&](const V2& q) {
      return std::min(corner_lane_margin(w.s, sp, q), clearance) - w.p.set_play.corner_spot_drift_cost * (q - nominal).norm();
    };
    V2 want = current;
    double best = score(current) + w.p.set_play.corner_spot_keep_bonus;
    const int steps = static_cast<int>(std::floor(w.p.set_play.corner_spot_search / w.p.set_play.corner_spot_grid));
    for (int i = -steps; i <= steps; ++i)
      for (int j = -steps; j <= steps; ++j) {
        const V2 q = nominal + w.p.set_play.corner_spot_grid * V2(i, j);
        if ((q - nominal).norm() > w.p.set_play.corner_spot_search || q.y() > b.y_max || std::abs(q.x()) > b.x_max ||
            (q - sp.ball).norm() < b.keep)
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
