#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "agents/motion.h"
#include "test_random.h"

using namespace mslsim;
using namespace mslsim::agents;

namespace {
MotionParams motion_params() {
  MotionParams m;
  m.planner = MotionPlanner::VelocityLimiting;
  m.position_gain = 3.0;
  m.heading_gain = 4.0;
  m.arrive_tolerance = 0.05;
  m.obstacle_clearance = 0.15;
  m.field_margin = 0.5;
  return m;
}
}  // namespace

TEST(Motion, ApproachSpeedIsTheTrapezoidalProfile) {
  // Far away: cruise at vmax; within the braking distance v^2 / 2a: sqrt(2 a d).
  EXPECT_DOUBLE_EQ(approach_speed(10.0, 5.0, 2.5, 100.0), 5.0);
  EXPECT_NEAR(approach_speed(2.0, 5.0, 2.5, 100.0), std::sqrt(10.0), 1e-12);
  EXPECT_NEAR(approach_speed(0.01, 5.0, 2.5, 3.0), 0.03, 1e-12);  // linear near the target
  EXPECT_DOUBLE_EQ(approach_speed(0.0, 5.0, 2.5, 3.0), 0.0);
}

TEST(Motion, SubTargetGoesAroundTheObstacleAndIgnoresFreePaths) {
  const std::vector<strategy::Circle> none;
  EXPECT_EQ(sub_target(V2(0, 0), V2(0, 5), none, 0.45), V2(0, 5));
  // An obstacle on the straight line, slightly to the right: pass it on the left.
  const std::vector<strategy::Circle> one{{V2(0.1, 2.5), 0.3}};
  const V2 via = sub_target(V2(0, 0), V2(0, 5), one, 0.45);
  EXPECT_LT(via.x(), 0.0);
  EXPECT_GT((via - one[0].centre).norm(), 0.75);  // outside the inflated zone
  // The straight segments start -> via and via -> target clear the zone... at least to via.
  const V2 d = via.normalized();
  const double across = std::abs(one[0].centre.x() * d.y() - one[0].centre.y() * d.x());
  EXPECT_GT(across, 0.3);
  // An obstacle beside the path is ignored.
  const std::vector<strategy::Circle> aside{{V2(2.0, 2.5), 0.3}};
  EXPECT_EQ(sub_target(V2(0, 0), V2(0, 5), aside, 0.45), V2(0, 5));
}

TEST(Motion, DriveCommandsStayWithinTheLimits) {
  const auto robot = RobotBelief{};
  const auto motion = motion_params();
  test::Noise n(17);
  for (int k = 0; k < 1000; ++k) {
    MotionGoal g;
    g.target = V2(n.uniform(-12, 12), n.uniform(-8, 8));
    g.heading = n.uniform(-4, 4);
    if (k % 3 == 0) {
      g.velocity_mode = true;
      g.velocity = V2(n.uniform(-20, 20), n.uniform(-20, 20));
    }
    SelfState self{V2(n.uniform(-7, 7), n.uniform(-11, 11)), V2(n.uniform(-2, 2), n.uniform(-2, 2)),
                   n.uniform(-4, 4), k % 2 == 0};
    std::vector<strategy::Circle> obstacles;
    for (int o = 0; o < 4; ++o) obstacles.push_back({V2(n.uniform(-7, 7), n.uniform(-11, 11)), robot.radius});
    const DriveCommand c = drive(g, self, obstacles, motion, robot, kFieldMsl2024);
    const double speed = std::hypot(c.vx, c.vy);
    EXPECT_LE(speed, robot.max_speed + 1e-9);
    if (self.has_ball) {
      EXPECT_LE(c.vx, robot.with_ball_forward + 1e-9);
      EXPECT_GE(c.vx, -robot.with_ball_sideways - 1e-9);
      EXPECT_LE(std::abs(c.vy), robot.with_ball_sideways + 1e-9);
      EXPECT_LE(std::abs(c.omega), robot.with_ball_omega + 1e-9);
    } else {
      EXPECT_LE(std::abs(c.omega), robot.max_omega + 1e-9);
    }
    EXPECT_TRUE(std::isfinite(c.vx) && std::isfinite(c.vy) && std::isfinite(c.omega));
  }
}

TEST(Motion, CommandIsInTheRobotFrame) {
  const auto robot = RobotBelief{};
  MotionGoal g;
  g.target = V2(0, 10);
  g.heading = std::numbers::pi / 2;
  g.avoid_obstacles = false;
  // Facing +y (team frame) and going +y: all of it is forward speed.
  const DriveCommand fwd =
      drive(g, SelfState{V2(0, 0), V2::Zero(), std::numbers::pi / 2, false}, {}, motion_params(), robot, kFieldMsl2024);
  EXPECT_NEAR(fwd.vx, robot.max_speed, 1e-9);
  EXPECT_NEAR(fwd.vy, 0.0, 1e-9);
  EXPECT_NEAR(fwd.omega, 0.0, 1e-12);
  // Facing +x: the same motion is to the robot's left.
  const DriveCommand left = drive(g, SelfState{V2(0, 0), V2::Zero(), 0.0, false}, {}, motion_params(), robot, kFieldMsl2024);
  EXPECT_NEAR(left.vx, 0.0, 1e-9);
  EXPECT_NEAR(left.vy, robot.max_speed, 1e-9);
  EXPECT_GT(left.omega, 0.0);  // turning counter-clockwise towards +y
}

TEST(Motion, TargetsStayOnTheFieldAndKicksPassThrough) {
  const auto robot = RobotBelief{};
  MotionGoal g;
  g.target = V2(50, 0);  // far outside
  g.avoid_obstacles = false;
  g.kick = true;
  g.kick_speed = 6.0;
  g.kick_lob_angle = 0.5;
  g.handler_on = false;
  // At the clamp limit (half width + margin = 7.5 m) the robot stops.
  const DriveCommand c = drive(g, SelfState{V2(7.5, 0), V2::Zero(), 0.0, false}, {}, motion_params(), robot, kFieldMsl2024);
  EXPECT_NEAR(c.vx, 0.0, 1e-9);
  EXPECT_TRUE(c.kick);
  EXPECT_DOUBLE_EQ(c.kick_speed, 6.0);
  EXPECT_DOUBLE_EQ(c.kick_lob_angle, 0.5);
  EXPECT_FALSE(c.handler_on);
}

TEST(Motion, ClipWithBallKeepsTheDirection) {
  const V2 v = clip_with_ball(V2(3.0, 1.0), 1.5, 0.5);
  EXPECT_NEAR(v.x(), 1.5, 1e-12);
  EXPECT_NEAR(v.y(), 0.5, 1e-12);
  const V2 back = clip_with_ball(V2(-2.0, 0.0), 1.5, 0.5);
  EXPECT_NEAR(back.x(), -0.5, 1e-12);
}

TEST(Motion, AnExtraCircleIsPassedAround) {
  // A robot that must get behind a ball from the wrong side goes around it.
  const auto robot = RobotBelief{};
  MotionGoal g;
  g.target = V2(7.44, 11.08);
  g.heading = -2.77;
  g.avoid_extra = true;
  g.extra = {V2(6.75, 10.75), 0.26};
  const SelfState self{V2(6.06, 9.96), V2::Zero(), -2.79, false};
  const DriveCommand c = drive(g, self, {}, motion_params(), robot, kFieldMsl2024);
  const V2 v = from_robot_frame(V2(c.vx, c.vy), self.theta);
  const V2 to_ball = V2(6.75, 10.75) - self.pos;
  // The motion turns away from the ball's side: its angle to the ball direction grows.
  const double straight = std::acos((g.target - self.pos).normalized().dot(to_ball.normalized()));
  const double actual = std::acos(v.normalized().dot(to_ball.normalized()));
  EXPECT_GT(actual, straight + 0.2);
}
