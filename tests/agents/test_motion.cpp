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
  EXPECT_EQ(sub_target(V2(0, 0), V2(0, 5), none, 0.45, MotionParams{}), V2(0, 5));
  // An obstacle on the straight line, slightly to the right: pass it on the left.
  const std::vector<strategy::Circle> one{{V2(0.1, 2.5), 0.3}};
  const V2 via = sub_target(V2(0, 0), V2(0, 5), one, 0.45, MotionParams{});
  EXPECT_LT(via.x(), 0.0);
  EXPECT_GT((via - one[0].centre).norm(), 0.75);  // outside the inflated zone
  // The straight segments start -> via and via -> target clear the zone... at least to via.
  const V2 d = via.normalized();
  const double across = std::abs(one[0].centre.x() * d.y() - one[0].centre.y() * d.x());
  EXPECT_GT(across, 0.3);
  // An obstacle beside the path is ignored.
  const std::vector<strategy::Circle> aside{{V2(2.0, 2.5), 0.3}};
  EXPECT_EQ(sub_target(V2(0, 0), V2(0, 5), aside, 0.45, MotionParams{}), V2(0, 5));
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
    for (int o = 0; o < 4; ++o)
      obstacles.push_back({V2(n.uniform(-7, 7), n.uniform(-11, 11)), robot.radius});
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
  const DriveCommand fwd = drive(g, SelfState{V2(0, 0), V2::Zero(), std::numbers::pi / 2, false},
                                 {}, motion_params(), robot, kFieldMsl2024);
  EXPECT_NEAR(fwd.vx, robot.max_speed, 1e-9);
  EXPECT_NEAR(fwd.vy, 0.0, 1e-9);
  EXPECT_NEAR(fwd.omega, 0.0, 1e-12);
  // Facing +x: the same motion is to the robot's left.
  const DriveCommand left = drive(g, SelfState{V2(0, 0), V2::Zero(), 0.0, false}, {},
                                  motion_params(), robot, kFieldMsl2024);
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
  const DriveCommand c = drive(g, SelfState{V2(7.5, 0), V2::Zero(), 0.0, false}, {},
                               motion_params(), robot, kFieldMsl2024);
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

// ---- brake_for_obstacles ---------------------------------------------------------------------

TEST(Motion, BrakeForObstaclesHandWorked) {
  const std::vector<strategy::Circle> o{{V2(2, 0), 0.3}};
  // Room 2 - 0.3 - 0.3 - 0.05 = 1.35 m: closing at most sqrt(2 * 2.5 * 1.35) = 2.598 m/s.
  const V2 fast = brake_for_obstacles(V2(4, 1), V2(0, 0), o, 0.3, 0.05, 2.5);
  EXPECT_NEAR(fast.x(), std::sqrt(6.75), 1e-12);
  EXPECT_NEAR(fast.y(), 1.0, 1e-12);
  EXPECT_EQ(brake_for_obstacles(V2(2, 1), V2(0, 0), o, 0.3, 0.05, 2.5), V2(2, 1));    // slow enough
  EXPECT_EQ(brake_for_obstacles(V2(-3, 1), V2(0, 0), o, 0.3, 0.05, 2.5), V2(-3, 1));  // moving away
  // In contact: no closing at all, sliding past is still allowed.
  const std::vector<strategy::Circle> touching{{V2(0.5, 0), 0.3}};
  const V2 stop = brake_for_obstacles(V2(4, 1), V2(0, 0), touching, 0.3, 0.05, 2.5);
  EXPECT_NEAR(stop.x(), 0.0, 1e-12);
  EXPECT_NEAR(stop.y(), 1.0, 1e-12);
}

TEST(Motion, BrakeForOneObstacleRandom) {
  test::Noise n(107);
  for (int k = 0; k < 1000; ++k) {
    const V2 self(n.uniform(-5, 5), n.uniform(-5, 5));
    const double a = n.uniform(-std::numbers::pi, std::numbers::pi), dist = n.uniform(0.1, 5.0);
    const std::vector<strategy::Circle> o{
        {self + dist * V2(std::cos(a), std::sin(a)), n.uniform(0.2, 0.4)}};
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

TEST(Motion, BrakeForObstaclesWithinAQuarterTurnRandom) {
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
      EXPECT_LE(out.dot(dirs[i]), std::sqrt(2.0 * 2.5 * std::max(0.0, dists[i] - 0.65)) + 1e-9)
          << k << " " << i;
  }
}

namespace {
// The plain definition: every obstacle's limit kept, the passes repeated until none cuts.
V2 brake_keeping_every_limit(const V2& v, const V2& self,
                             const std::vector<strategy::Circle>& obstacles, double radius,
                             double gap, double amax, const std::vector<V2>& velocities) {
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
}  // namespace

TEST(Motion, BrakeForObstaclesLeavesOutOnlyLimitsThatCannotCut) {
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

TEST(Motion, BrakeForObstaclesNeverSpeedsUpRandom) {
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
TEST(Motion, BrakeForObstaclesHoldsForEveryObstacleOfAWedge) {
  const double c = 0.5, s = std::sqrt(3.0) / 2.0;
  const V2 ua(c, s), ub(c, -s);
  const double contact = 0.3 + 0.3 + 0.05;  // room 0 to both
  const std::vector<strategy::Circle> o{{contact * ua, 0.3}, {contact * ub, 0.3}};
  const V2 out = brake_for_obstacles(V2(1, 0), V2(0, 0), o, 0.3, 0.05, 2.5);
  EXPECT_LE(out.dot(ua), 1e-9) << out.transpose();  // fails: 0.375
  EXPECT_LE(out.dot(ub), 1e-9) << out.transpose();
}

// Moving obstacles: the limit is on the closing speed, never a drive towards one coming at us.
TEST(Motion, BrakeForMovingObstaclesHandWorked) {
  const std::vector<strategy::Circle> o{{V2(2, 0), 0.3}};
  // Room 1.35 m: 2.598 m/s of closing. Moving away at 1 m/s, it could brake to a stop in
  // 1 / (2 * 2.5) = 0.2 m more: room 1.55 m, sqrt(2 * 2.5 * 1.55) = 2.784 m/s (not 2.598 + 1).
  const std::vector<V2> away{V2(1, 0.7)};
  EXPECT_NEAR(brake_for_obstacles(V2(4, 1), V2(0, 0), o, 0.3, 0.05, 2.5, away).x(), std::sqrt(7.75),
              1e-12);
  // Coming at us at 2 m/s: 0.598 m/s; at 3 m/s: not at all (it is not pushed back, though).
  const std::vector<V2> coming{V2(-2, 0)}, fast{V2(-3, 0)};
  EXPECT_NEAR(brake_for_obstacles(V2(4, 1), V2(0, 0), o, 0.3, 0.05, 2.5, coming).x(),
              std::sqrt(6.75) - 2.0, 1e-12);
  EXPECT_NEAR(brake_for_obstacles(V2(4, 1), V2(0, 0), o, 0.3, 0.05, 2.5, fast).x(), 0.0, 1e-12);
  EXPECT_EQ(brake_for_obstacles(V2(-1, 1), V2(0, 0), o, 0.3, 0.05, 2.5, fast), V2(-1, 1));
  // An obstacle beyond the velocities given stands still (the set-piece zone appended last).
  const std::vector<strategy::Circle> two{{V2(2, 0), 0.3}, {V2(0, 2), 0.3}};
  const V2 out = brake_for_obstacles(V2(0, 4), V2(0, 0), two, 0.3, 0.05, 2.5, away);
  EXPECT_NEAR(out.y(), std::sqrt(6.75), 1e-12);
}

TEST(Motion, BrakeForMovingObstaclesRandom) {
  test::Noise n(110);
  for (int k = 0; k < 1000; ++k) {
    std::vector<strategy::Circle> o;
    std::vector<V2> w;
    const int m = 1 + k % 3;
    for (int i = 0; i < m; ++i) {
      const double a =
          n.uniform(-0.25 * std::numbers::pi, 0.25 * std::numbers::pi);  // within a quarter turn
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
      const double allowed = std::max(
          0.0, std::sqrt(2.0 * 2.5 * std::max(0.0, dist - 0.65) + w_away * w_away) + w_coming);
      EXPECT_LE(out.dot(u), allowed + 1e-9) << k << " " << i;
    }
  }
}

// ---- sub_target near zone edges --------------------------------------------------------------

TEST(Motion, SubTargetNearAZoneEdgeNeedsNoDetour) {
  // Obstacle at (4, 0), radius 0.3, inflated by 0.45: zone radius 0.75. The straight path from
  // the origin runs through its centre.
  const std::vector<strategy::Circle> o{{V2(4, 0), 0.3}};
  const double inflate = 0.45, r = 0.75;
  // A target 5 cm beyond the zone's far edge: on the edge, no detour.
  EXPECT_EQ(sub_target(V2(0, 0), V2(4 + r + 0.05, 0), o, inflate, MotionParams{}),
            V2(4 + r + 0.05, 0));
  // 0.5 m beyond it: a detour beside the obstacle, just outside its zone.
  const V2 via = sub_target(V2(0, 0), V2(4 + r + 0.5, 0), o, inflate, MotionParams{});
  EXPECT_NE(via, V2(4 + r + 0.5, 0));
  EXPECT_GT((via - o[0].centre).norm(), r);
  EXPECT_NEAR(via.x(), 4.0, 1e-12);  // beside the centre, across the path
  // From inside the zone towards a target on its edge: no escape manoeuvre either.
  EXPECT_EQ(sub_target(V2(4.5, 0.1), V2(4, r + 0.05), o, inflate, MotionParams{}), V2(4, r + 0.05));
}

TEST(Motion, SubTargetNearAZoneEdgeRandom) {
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
    EXPECT_EQ(sub_target(from, to, o, inflate, MotionParams{}), to) << k;
    // Control: the target well beyond the edge behind the obstacle, the robot outside in front
    // of it on the same line: a detour.
    const V2 far_to = c + (r + n.uniform(0.2, 2.0)) * V2(std::cos(a), std::sin(a));
    const V2 far_from = c - (r + n.uniform(0.2, 4.0)) * V2(std::cos(a), std::sin(a));
    const V2 via = sub_target(far_from, far_to, o, inflate, MotionParams{});
    EXPECT_NE(via, far_to) << k;
    EXPECT_GT((via - c).norm(), r) << k;
  }
}
