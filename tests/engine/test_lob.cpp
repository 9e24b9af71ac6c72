// Lob kicks against the ballistic formula: apex v^2 sin^2(a) / 2g, range v^2 sin(2a) / g,
// bounce apexes falling by e^2; the ball passes over robots lower than it.
#include <gtest/gtest.h>

#include "engine_test_support.h"

namespace mslsim::engine::testing {
namespace {

struct Flight {
  double apex1 = 0.0, apex2 = 0.0, apex3 = 0.0;
  double range = -1.0;
  Vec2 launch;
};

Flight lob(EngineParams p, double speed, double angle) {
  World w(p, 1);
  clear_robots(w);
  give_ball(w, Team::Home, 1, {0.0, -9.0, kPi / 2});
  EXPECT_TRUE(w.robot(Team::Home, 1).has_ball);
  w.command(Team::Home, 1, kick_command(speed, angle));
  w.step();
  w.set_robot_active(Team::Home, 1, false);
  Flight f;
  f.launch = {w.state().ball.x, w.state().ball.y};
  int bounces = 0;
  double prev_vz = w.state().ball.vz;
  double* apex[3] = {&f.apex1, &f.apex2, &f.apex3};
  while (bounces < 3 && w.time() < 10.0) {
    w.step();
    const BallState& b = w.state().ball;
    *apex[bounces] = std::max(*apex[bounces], b.z);
    if (prev_vz < 0.0 && b.vz > 0.0) {  // a bounce in this step
      if (bounces == 0) f.range = std::hypot(b.x - f.launch.x, b.y - f.launch.y);
      ++bounces;
    }
    if (b.vz == 0.0 && b.z == 0.0) break;
    prev_vz = b.vz;
  }
  return f;
}

TEST(Lob, FlightMatchesTheBallisticFormula) {
  const EngineParams p = quiet_params();
  const double g = p.ball.gravity;
  for (double speed : {4.0, 6.5, 9.0}) {
    for (double deg : {20.0, 37.0, 45.0}) {
      const double a = deg * kPi / 180.0;
      const Flight f = lob(p, speed, a);
      const double vz = speed * std::sin(a), vh = speed * std::cos(a);
      const double apex = vz * vz / (2.0 * g);
      EXPECT_NEAR(f.apex1, apex, vz * p.dt) << speed << " " << deg;
      EXPECT_NEAR(f.range, vh * 2.0 * vz / g, vh * p.dt + 1e-6) << speed << " " << deg;
      const double e2 = p.ball.floor_restitution * p.ball.floor_restitution;
      EXPECT_NEAR(f.apex2, e2 * apex, vz * p.dt) << speed << " " << deg;
      EXPECT_NEAR(f.apex3, e2 * e2 * apex, vz * p.dt) << speed << " " << deg;
    }
  }
}

TEST(Lob, AnglesAndSpeedAreClampedToTheKicker) {
  const EngineParams p = quiet_params();
  const double g = p.ball.gravity;
  // 5 deg is raised to the lowest lob angle; 12 m/s is cut to the fastest lob.
  const Flight low = lob(p, 12.0, 5.0 * kPi / 180.0);
  const double v = p.robot.max_lob_speed, a = p.robot.min_lob_angle;
  EXPECT_NEAR(low.apex1, std::pow(v * std::sin(a), 2) / (2.0 * g), 0.02);
  const Flight high = lob(p, 5.0, 80.0 * kPi / 180.0);
  EXPECT_NEAR(high.apex1, std::pow(5.0 * std::sin(p.robot.max_lob_angle), 2) / (2.0 * g), 0.02);
}

TEST(Lob, PassesOverARobotLowerThanTheBall) {
  for (bool lobbed : {true, false}) {
    World w(quiet_params(), 1);
    clear_robots(w);
    give_ball(w, Team::Home, 1, {0.0, -9.0, kPi / 2});
    add_robot(w, Team::Away, 2, {0.0, -6.0, -kPi / 2});
    w.command(Team::Home, 1, kick_command(8.0, lobbed ? kPi / 4 : 0.0));
    bool away_touched = false;
    for (int k = 0; k < 1000; ++k) {
      w.step();
      for (const Event& e : w.events())
        if ((e.kind == EventKind::Impact || e.kind == EventKind::Touch) && e.team == Team::Away)
          away_touched = true;
    }
    EXPECT_EQ(away_touched, !lobbed) << (lobbed ? "lob" : "flat");
  }
}

}  // namespace
}  // namespace mslsim::engine::testing
