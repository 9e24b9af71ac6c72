// The one-robot penalty-area rule on the agents' side (docs/design.md §3b,
// FoulRule::PenaltyAreaCrowded). Expectations come from the rulebook box (2.25 m deep, 6.9 m wide
// on the 22 m field) written out here, a brute-force scan of the area's edge, and dense sampling of
// paths.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "agents/penalty_area_rule.h"
#include "agents/role_behaviours.h"
#include "matches/config/agent_params.h"
#include "test_random.h"

using namespace mslsim;
using namespace mslsim::agents;

namespace {

constexpr double kMargin = 0.3;
constexpr double kSettle = 0.15;
// The msl2024 penalty area in the team frame (goal line y = -11), grown by kMargin.
constexpr double kHalfWidth = 6.9 / 2.0 + kMargin;
constexpr double kFront = -11.0 + 2.25 + kMargin;

bool in_box(const V2& p, double grow = 0.0) {
  return std::abs(p.x()) < kHalfWidth + grow && p.y() < kFront + grow;
}

// Distance from p to the edge (front line and both sides down to the goal line).
double to_edge(const V2& p) {
  const double front = std::hypot(std::max(0.0, std::abs(p.x()) - kHalfWidth), p.y() - kFront);
  const double yc = std::clamp(p.y(), -11.0, kFront);
  const double side = std::hypot(std::abs(p.x()) - kHalfWidth, p.y() - yc);
  return std::min(front, side);
}

// The nearest edge point to p outside the disc (c, r), by scanning the edge at 1 mm.
double brute_nearest_edge(const V2& p, const std::optional<strategy::Circle>& keep_out) {
  double best = std::numeric_limits<double>::infinity();
  const auto visit = [&](const V2& q) {
    if (keep_out && (q - keep_out->centre).norm() < keep_out->radius) return;
    best = std::min(best, (q - p).norm());
  };
  const double step = 1e-3;
  for (double x = -kHalfWidth; x <= kHalfWidth; x += step) visit({x, kFront});
  for (double y = -11.0; y <= kFront; y += step) {
    visit({-kHalfWidth, y});
    visit({kHalfWidth, y});
  }
  return best;
}

GuardedArea area() { return guarded_area(kFieldMsl2024, kMargin); }

}  // namespace

TEST(PenaltyAreaRule, TheGuardedAreaIsTheRulebookBoxPlusTheMargin) {
  const GuardedArea a = area();
  EXPECT_DOUBLE_EQ(a.half_width, kHalfWidth);
  EXPECT_DOUBLE_EQ(a.front_y, kFront);
  EXPECT_DOUBLE_EQ(a.goal_line_y, -11.0);
  EXPECT_TRUE(inside(a, {0.0, -10.0}));
  EXPECT_TRUE(inside(a, {3.7, -8.5}));
  EXPECT_FALSE(inside(a, {3.75, -10.0}));  // on the edge: outside
  EXPECT_FALSE(inside(a, {0.0, kFront}));
  EXPECT_FALSE(inside(a, {0.0, -8.0}));
}

TEST(PenaltyAreaRule, NobodyNearTheAreaChangesNothing) {
  std::vector<AreaRequest> r(4);
  r[0] = {{0, 0}, {1, 2}};
  r[1] = {{-5, -9}, {-5, -10}};  // beside the area
  r[2] = {{2, -5}, {3, -6}};
  r[3] = {{6, -10.5}, {5, -10.5}};
  const AreaRuling out = keep_penalty_area_rule(r, area(), kSettle);
  EXPECT_EQ(out.permit, -1);
  for (int i = 0; i < 4; ++i) {
    EXPECT_FALSE(out.moved[i]);
    EXPECT_EQ(out.targets[i], r[i].target);
  }
}

TEST(PenaltyAreaRule, TheRobotAlreadyInsideKeepsThePermitOverADeeperNewcomer) {
  std::vector<AreaRequest> r(2);
  r[0] = {{-2.0, -5.0}, {0.0, -10.5}};  // outside, wants the goal mouth (deep)
  r[1] = {{1.0, -9.0}, {1.5, -8.7}};    // inside, wants a shallow spot
  const AreaRuling out = keep_penalty_area_rule(r, area(), kSettle);
  EXPECT_EQ(out.permit, 1);
  EXPECT_EQ(out.targets[1], r[1].target);
  // The newcomer waits at the nearest edge point: straight out of the front line.
  EXPECT_NEAR(out.targets[0].x(), 0.0, 1e-12);
  EXPECT_NEAR(out.targets[0].y(), kFront, 1e-12);
}

TEST(PenaltyAreaRule, OfTwoRobotsInsideTheDeeperStaysAndTheOtherTakesTheShortestWayOut) {
  std::vector<AreaRequest> r(2);
  r[0] = {{-3.0, -9.5}, {0.0, -10.0}, true, false, 1};  // near the left edge, wants the middle
  r[1] = {{0.5, -10.2}, {0.5, -10.2}};                  // deeper, stays
  const AreaRuling out = keep_penalty_area_rule(r, area(), kSettle);
  EXPECT_EQ(out.permit, 1);
  EXPECT_FALSE(out.moved[1]);
  // Out through the left edge (0.75 m away), not the front one nearest to its target.
  EXPECT_NEAR(out.targets[0].x(), -kHalfWidth, 1e-12);
  EXPECT_NEAR(out.targets[0].y(), -9.5, 1e-12);
}

TEST(PenaltyAreaRule, TheBallChaserGetsThePermitEvenOverARobotInside) {
  std::vector<AreaRequest> r(3);
  r[0] = {{-1.0, -9.5}, {-1.0, -9.5}};                // a marker inside
  r[1] = {{0.0, -6.0}, {0.5, -10.0}, true, true};     // attacker main after the ball in the area
  r[2] = {{2.0, -7.0}, {1.0, -9.0}, true, false, 1};  // defender main
  const AreaRuling out = keep_penalty_area_rule(r, area(), kSettle);
  EXPECT_EQ(out.permit, 1);
  EXPECT_EQ(out.targets[1], r[1].target);
  EXPECT_FALSE(in_box(out.targets[0]));
  EXPECT_FALSE(in_box(out.targets[2]));
}

TEST(PenaltyAreaRule, TheDefenderMainWinsOverAMarkerWhenNeitherIsInside) {
  std::vector<AreaRequest> r(2);
  r[0] = {{-3.0, -6.0}, {-1.0, -10.5}, true, false, 0};  // marker, deeper target
  r[1] = {{3.0, -6.0}, {1.0, -8.6}, true, false, 1};     // defender main
  const AreaRuling out = keep_penalty_area_rule(r, area(), kSettle);
  EXPECT_EQ(out.permit, 1);
  EXPECT_FALSE(in_box(out.targets[0]));
}

// At STOP every robot's target is where it stands. One walked out to the edge stops within its
// arrival tolerance, a few cm inside the guarded area; it is not sent to the edge again each
// time its noisy position says "inside" (that was move_to <-> stop every few ticks).
TEST(PenaltyAreaRule, ARobotStandingInTheMarginBandIsNotMovedAgain) {
  std::vector<AreaRequest> r(2);
  r[0] = {{0.5, -9.9}, {0.5, -9.9}};       // the permit holder, deep inside
  const V2 band{kHalfWidth - 0.03, -9.6};  // 3 cm inside the guarded edge
  r[1] = {band, band};
  AreaRuling out = keep_penalty_area_rule(r, area(), kSettle);
  EXPECT_EQ(out.permit, 0);
  EXPECT_FALSE(out.moved[1]);
  EXPECT_EQ(out.targets[1], band);
  // Deeper than the band (inside the settled area) it is still sent out by the shortest way.
  r[1] = {{kHalfWidth - kSettle - 0.05, -9.6}, {kHalfWidth - kSettle - 0.05, -9.6}};
  out = keep_penalty_area_rule(r, area(), kSettle);
  EXPECT_TRUE(out.moved[1]);
  EXPECT_NEAR(out.targets[1].x(), kHalfWidth, 1e-12);
  // And a robot in the band that wants to go deeper is a claim as before.
  r[1] = {band, {1.0, -10.0}};
  out = keep_penalty_area_rule(r, area(), kSettle);
  EXPECT_TRUE(out.moved[1]);
  EXPECT_FALSE(in_box(out.targets[1]));
}

TEST(PenaltyAreaRule, ARobotWithTheBallInsideOccupiesTheAreaAndIsNeverMoved) {
  std::vector<AreaRequest> r(2);
  r[0] = {{0.0, -6.0}, {0.0, -10.0}, true, true};   // urgent, but ...
  r[1] = {{0.5, -9.5}, {0.7, -9.4}, false, false};  // ... a team-mate has the ball inside
  const AreaRuling out = keep_penalty_area_rule(r, area(), kSettle);
  EXPECT_EQ(out.permit, 1);
  EXPECT_FALSE(out.moved[1]);
  EXPECT_FALSE(in_box(out.targets[0]));
}

TEST(PenaltyAreaRule, AnOutsideRobotGoesRoundTheAreaNotThroughIt) {
  std::vector<AreaRequest> r(2);
  r[0] = {{0.0, -10.0}, {0.0, -10.0}};   // inside: holds the permit
  r[1] = {{-4.5, -10.0}, {4.5, -10.0}};  // beside it, wants the other side
  AreaRuling out = keep_penalty_area_rule(r, area(), kSettle);
  EXPECT_EQ(out.permit, 0);
  EXPECT_NEAR(out.targets[1].x(), -kHalfWidth, 1e-12);  // first the near front corner
  EXPECT_NEAR(out.targets[1].y(), kFront, 1e-12);
  // From that corner on, the far corner (along the front edge) ...
  r[1].pos = out.targets[1];
  out = keep_penalty_area_rule(r, area(), kSettle);
  EXPECT_NEAR(out.targets[1].x(), kHalfWidth, 1e-12);
  EXPECT_NEAR(out.targets[1].y(), kFront, 1e-12);
  // ... and from there straight to the target.
  r[1].pos = out.targets[1];
  out = keep_penalty_area_rule(r, area(), kSettle);
  EXPECT_FALSE(out.moved[1]);
  // With nobody in the area the straight path is fine.
  r[0].pos = r[0].target = V2(0.0, -4.0);
  r[1].pos = V2(-4.5, -10.0);
  out = keep_penalty_area_rule(r, area(), kSettle);
  EXPECT_EQ(out.permit, -1);
  EXPECT_FALSE(out.moved[1]);
}

TEST(PenaltyAreaRule, MovedTargetsKeepOutOfTheSetPieceZone) {
  // A free kick on the penalty-mark line, 1.05 m before the area: the nearest edge point of a
  // target under the ball is in the 3.3 m circle; the moved one is on the circle's rim.
  const strategy::Circle zone{V2(0.0, -7.4), 3.3};
  std::vector<AreaRequest> r(2);
  r[0] = {{0.0, -10.0}, {0.0, -10.0}};
  r[1] = {{0.5, -9.0}, {0.5, -9.2}};
  const AreaRuling out = keep_penalty_area_rule(r, area(), kSettle, zone);
  EXPECT_EQ(out.permit, 0);
  EXPECT_GE((out.targets[1] - zone.centre).norm(), zone.radius - 1e-9);
  EXPECT_LT(to_edge(out.targets[1]), 1e-9);
  EXPECT_NEAR((out.targets[1] - r[1].target).norm(), brute_nearest_edge(r[1].target, zone), 2e-3);
}

TEST(PenaltyAreaRule, RandomTeamsNeverHaveTwoTargetsInside) {
  test::Noise n(2024);
  const GuardedArea a = area();
  int moved_in = 0, detours = 0, zoned = 0;  // how often each branch ran
  for (int k = 0; k < 1000; ++k) {
    const int count = 2 + static_cast<int>(n.uniform() * 3.0);  // 2..4 field robots
    std::vector<AreaRequest> r(count);
    int urgent = -1;
    if (n.uniform() < 0.5) urgent = static_cast<int>(n.uniform() * count);
    for (int i = 0; i < count; ++i) {
      // Around the own penalty area: about half the points fall inside.
      r[i].pos = V2(n.uniform(-6.5, 6.5), n.uniform(-11.4, -5.0));
      r[i].target = V2(n.uniform(-6.5, 6.5), n.uniform(-11.4, -5.0));
      r[i].movable = n.uniform() < 0.85;
      r[i].urgent = i == urgent;
      r[i].rank = n.uniform() < 0.3 ? 1 : 0;
    }
    std::optional<strategy::Circle> zone;
    if (n.uniform() < 0.3)
      zone = strategy::Circle{V2(n.uniform(-4, 4), n.uniform(-8.0, -6.0)), 3.3};
    const AreaRuling out = keep_penalty_area_rule(r, a, kSettle, zone);

    int fixed_inside = 0, movable_inside = 0;
    for (int i = 0; i < count; ++i) {
      if (!r[i].movable && in_box(r[i].pos)) ++fixed_inside;
      // A robot standing in the band between the settled and the guarded area is no claim.
      const bool standing_in_band =
          (r[i].target - r[i].pos).norm() <= kSettle && !in_box(r[i].pos, -kSettle);
      if (r[i].movable && in_box(out.targets[i]) &&
          !(standing_in_band && out.targets[i] == r[i].target))
        ++movable_inside;
      if (!r[i].movable) {
        EXPECT_EQ(out.targets[i], r[i].target) << k;
      }
    }
    // At most one robot inside the area + margin: a robot with the ball that cannot be moved
    // inside leaves no room for any other.
    if (fixed_inside > 0) {
      EXPECT_EQ(movable_inside, 0) << "case " << k;
    } else {
      EXPECT_LE(movable_inside, 1) << "case " << k;
    }

    bool any_claim = false;
    for (int i = 0; i < count; ++i)
      any_claim = any_claim || in_box(r[i].pos, -kSettle) ||
                  (r[i].movable && in_box(r[i].target)) || (!r[i].movable && in_box(r[i].pos));
    EXPECT_EQ(out.permit >= 0, any_claim) << k;
    if (out.permit >= 0) {
      // The permit holder keeps its target; a robot already inside holds it unless the ball
      // chaser or a robot that cannot be moved needs it.
      EXPECT_EQ(out.targets[out.permit], r[out.permit].target) << k;
      if (!r[out.permit].urgent && fixed_inside == 0 &&
          !(urgent >= 0 && in_box(r[urgent].target))) {
        bool someone_inside = false;
        for (int i = 0; i < count; ++i)
          someone_inside = someone_inside || in_box(r[i].pos, -kSettle);
        if (someone_inside) {
          EXPECT_TRUE(in_box(r[out.permit].pos, -kSettle)) << k;
        }
      }
    }
    for (int i = 0; i < count; ++i) {
      if (i == out.permit || !r[i].movable) continue;
      if (!in_box(r[i].target)) {
        // An outside target is left alone unless the straight path crosses the area while it
        // is held; then the robot heads for a front corner first. Sampled, a second method.
        bool crosses_area = false;
        for (int j = 1; j < 2000; ++j) {
          const double u = j / 2000.0;
          crosses_area =
              crosses_area || in_box(r[i].pos + u * (r[i].target - r[i].pos), -kSettle - 1e-3);
        }
        if (!out.moved[i]) {
          const bool inside_now = in_box(r[i].pos, -kSettle);
          EXPECT_TRUE(!crosses_area || inside_now || out.permit < 0)
              << "case " << k << " robot " << i;
          EXPECT_EQ(out.targets[i], r[i].target);
        } else {
          ++detours;
          EXPECT_NEAR(std::abs(out.targets[i].x()), kHalfWidth, 1e-12) << k;
          EXPECT_NEAR(out.targets[i].y(), kFront, 1e-12) << k;
        }
        continue;
      }
      // A target inside, moved: onto the edge (outside the zone).
      ASSERT_TRUE(out.moved[i]) << k;
      ++moved_in;
      const V2 q = out.targets[i];
      const bool corner =
          std::abs(std::abs(q.x()) - kHalfWidth) < 1e-12 && std::abs(q.y() - kFront) < 1e-12;
      EXPECT_LT(to_edge(q), 1e-9) << k;
      // The edge point nearest to the target, or to the robot when it is inside (its way out).
      const V2 from = in_box(r[i].pos, -kSettle) ? r[i].pos : r[i].target;
      if (!corner) {
        EXPECT_NEAR((q - from).norm(), brute_nearest_edge(from, zone), 2e-3) << k;
        if (zone) {
          EXPECT_GE((q - zone->centre).norm(), zone->radius - 1e-9) << k;
          zoned += (nearest_outside(a, from) - q).norm() > 1e-6;
        }
      }
    }
  }
  EXPECT_GT(moved_in, 200);
  EXPECT_GT(detours, 20);
  EXPECT_GT(zoned, 20);
}

TEST(PenaltyAreaRule, TheDefenderMainBlocksOutsideTheAreaWhenTheBallIsBeyondIt) {
  const AgentParams p = agent_params(Config::defaults());
  const FieldGeometry f = kFieldMsl2024;
  Scene s;
  s.field = &f;
  s.params = &p;
  test::Noise n(77);
  int checked = 0;
  for (int k = 0; k < 1000; ++k) {
    s.ball.valid = true;
    s.ball.pos = V2(n.uniform(-6.8, 6.8), n.uniform(-10.8, 10.8));
    const V2 spot = block_spot(s);
    const V2 goal(0.0, -11.0);
    const V2 u = (s.ball.pos - goal).normalized();
    // Still on the ball-goal line, between goal and ball.
    EXPECT_NEAR(u.x() * (spot - goal).y() - u.y() * (spot - goal).x(), 0.0, 1e-3) << k;
    EXPECT_LT((spot - goal).norm(), (s.ball.pos - goal).norm()) << k;
    // A ball more than the marking distance beyond the grown area leaves room outside it.
    bool room = true;
    for (double d = 0.0; d <= p.defence.mark_dist; d += 0.01)
      room = room && !in_box(s.ball.pos - u * d, 0.0);
    if (room) {
      ++checked;
      EXPECT_FALSE(in_box(spot, -1e-9))
          << k << " ball " << s.ball.pos.transpose() << " spot " << spot.transpose();
      EXPECT_GE((spot - goal).norm(),
                std::min(p.defence.block_dist, 0.5 * (s.ball.pos - goal).norm()) - 1e-9);
    }
  }
  EXPECT_GT(checked, 800);
}

TEST(PenaltyAreaRule, OnlyTheFirstMarkerFollowsAnOpponentIntoTheArea) {
  const AgentParams p = agent_params(Config::defaults());
  const FieldGeometry f = kFieldMsl2024;
  Scene s;
  s.field = &f;
  s.params = &p;
  s.ball.valid = true;
  s.ball.pos = V2(0.0, 0.0);
  s.opponents = {{V2(0.0, 0.3), p.robot.radius},    // the ball carrier (not marked)
                 {V2(-1.0, -9.5), p.robot.radius},  // two attackers in our area
                 {V2(1.5, -9.8), p.robot.radius}};
  const V2 first = mark_spot(s, 0), second = mark_spot(s, 1);
  EXPECT_TRUE(in_box(first));  // goal-side of the nearer one, 1 m towards the goal
  EXPECT_FALSE(in_box(second, -1e-9));
  EXPECT_LT(to_edge(second), 1e-9);
}
