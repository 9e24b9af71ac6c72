// Where the ball's centre crossed a goal line (docs/design.md §5c): worked cases of the
// interpolation within a step, and every step that does not cross.
#include <gtest/gtest.h>

#include "matches/match/goal_line_crossing.h"

namespace mslsim {
namespace {

engine::BallState ball(double x, double y, double z = 0.0) {
  engine::BallState b;
  b.x = x;
  b.y = y;
  b.z = z;
  return b;
}

constexpr double kHalfLength = 11.0;

TEST(GoalLineCrossing, AStepOverTheAwayLineIsInterpolated) {
  // From y 10.96 to 11.06 at x 0.2 -> 0.3, z 0.4 -> 0.3, in 0.01 s: the line at 40% of the step.
  const auto c =
      goal_line_crossing(ball(0.2, 10.96, 0.4), 5.0, ball(0.3, 11.06, 0.3), 5.01, kHalfLength);
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->t, 5.004, 1e-12);
  EXPECT_NEAR(c->x, 0.24, 1e-12);
  EXPECT_DOUBLE_EQ(c->y, 11.0);
  EXPECT_NEAR(c->z, 0.36, 1e-12);
}

TEST(GoalLineCrossing, TheHomeGoalLineIsMinusHalfLength) {
  const auto c = goal_line_crossing(ball(-1.0, -10.9), 2.0, ball(-1.2, -11.1), 2.002, kHalfLength);
  ASSERT_TRUE(c);
  EXPECT_DOUBLE_EQ(c->y, -11.0);
  EXPECT_NEAR(c->x, -1.1, 1e-12);
  EXPECT_NEAR(c->t, 2.001, 1e-12);
}

TEST(GoalLineCrossing, ACentreOnTheLineCrossesWhenItLeaves) {
  // Exactly on the line before the step: the crossing is the step's start.
  const auto c = goal_line_crossing(ball(0.0, 11.0), 1.0, ball(0.1, 11.2), 1.01, kHalfLength);
  ASSERT_TRUE(c);
  EXPECT_DOUBLE_EQ(c->t, 1.0);
  EXPECT_DOUBLE_EQ(c->x, 0.0);
}

TEST(GoalLineCrossing, StepsThatDoNotCrossGiveNothing) {
  EXPECT_FALSE(goal_line_crossing(ball(0, 5), 0, ball(0, 6), 0.01, kHalfLength));  // in the field
  EXPECT_FALSE(
      goal_line_crossing(ball(0, 11.2), 0, ball(0, 11.3), 0.01, kHalfLength));  // beyond already
  EXPECT_FALSE(
      goal_line_crossing(ball(0, 11.1), 0, ball(0, 10.9), 0.01, kHalfLength));  // coming back in
  EXPECT_FALSE(goal_line_crossing(ball(0, -11.1), 0, ball(0, -10.9), 0.01, kHalfLength));
  EXPECT_FALSE(goal_line_crossing(ball(0, 10.9), 0, ball(0, 11.0), 0.01,
                                  kHalfLength));  // onto the line only
}

}  // namespace
}  // namespace mslsim
