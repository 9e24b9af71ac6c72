// The opponents' goal area on the agents' side (agents/goal_area_rule.h): worked cases on the
// 2024 field (goal line y = 11, area 0.75 m deep and 3.9 m wide), then random targets.
#include <gtest/gtest.h>

#include <cmath>

#include "agents/goal_area_rule.h"
#include "tests/agents/test_random.h"

using namespace mslsim;
using namespace mslsim::agents;

TEST(GoalAreaRule, TargetsInsideGoToTheNearestEdgeOfTheGrownArea) {
  const FieldGeometry f = kFieldMsl2024;
  // Grown by 0.2: front edge y = 11 - 0.75 - 0.2 = 10.05, sides |x| = 1.95 + 0.2 = 2.15.
  const V2 front = outside_opponent_goal_area(f, 0.2, V2(0.5, 10.8));
  EXPECT_NEAR(front.x(), 0.5, 1e-12);
  EXPECT_NEAR(front.y(), 10.05, 1e-12);
  const V2 side = outside_opponent_goal_area(f, 0.2, V2(1.9, 10.9));
  EXPECT_NEAR(side.x(), 2.15, 1e-12);
  EXPECT_NEAR(side.y(), 10.9, 1e-12);
  // Behind the goal line within the area's width: inside too (reached only through the area).
  const V2 behind = outside_opponent_goal_area(f, 0.2, V2(0.0, 11.3));
  EXPECT_NEAR(behind.y(), 10.05, 1e-12);
  // Outside, and the own goal area (the keeper's): unchanged.
  EXPECT_EQ(outside_opponent_goal_area(f, 0.2, V2(0.5, 9.9)), V2(0.5, 9.9));
  EXPECT_EQ(outside_opponent_goal_area(f, 0.2, V2(2.3, 10.8)), V2(2.3, 10.8));
  EXPECT_EQ(outside_opponent_goal_area(f, 0.2, V2(0.0, -10.8)), V2(0.0, -10.8));
}

TEST(GoalAreaRule, NoTargetEndsInsideRandom) {
  const FieldGeometry f = kFieldMsl2024;
  test::Noise n(31);
  const double margin = 0.2, hw = 0.5 * f.goal_area_width + margin,
               front = f.half_length() - f.goal_area_depth - margin;
  for (int k = 0; k < 1000; ++k) {
    const V2 t(n.uniform(-4, 4), n.uniform(8, 12));
    const V2 r = outside_opponent_goal_area(f, margin, t);
    const bool was_inside = std::abs(t.x()) < hw && t.y() > front;
    if (!was_inside) {
      EXPECT_EQ(r, t) << k;
      continue;
    }
    // On the boundary, by the shorter of the ways out: the front, or the nearer side edge
    // (which ends at the goal line: from behind it, the way is to that end).
    EXPECT_FALSE(std::abs(r.x()) < hw - 1e-9 && r.y() > front + 1e-9) << k;
    const double way = std::min(
        t.y() - front, std::hypot(hw - std::abs(t.x()), std::max(0.0, t.y() - f.half_length())));
    EXPECT_NEAR((r - t).norm(), way, 1e-9) << k;
  }
}
