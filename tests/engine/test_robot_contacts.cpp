// Robots are Box2D bodies: a robot driving into the barrier stops at it, two driving head on never
// overlap, and each contact that begins is a RobotContact event with its closing speed, checked
// against the speed the drive's acceleration gives over the gap.
#include <gtest/gtest.h>

#include <cmath>

#include "engine_test_support.h"

namespace mslsim::engine::testing {
namespace {

TEST(RobotContacts, RobotsCollideWithEachOtherAndTheBarrier) {
  const EngineParams p = quiet_params();
  World w(p, 3);
  clear_robots(w);
  add_robot(w, Team::Home, 1, {0.0, 0.0, 0.0});
  DriveCommand go;
  go.vx = 3.0;
  w.command(Team::Home, 1, go);
  // Drives along +x into the barrier at half_width + border and stays inside it.
  for (int k = 0; k < static_cast<int>(6.0 / p.dt); ++k) w.step();
  const double barrier = p.field.half_width() + p.field.border;
  EXPECT_LT(w.robot(Team::Home, 1).x + kMouth.x, barrier + 0.005);
  EXPECT_GT(w.robot(Team::Home, 1).x + kMouth.x, barrier - 0.05);
  // Two robots never overlap: their centres stay at least two front half-lengths apart head on.
  World v(p, 3);
  clear_robots(v);
  add_robot(v, Team::Home, 1, {-1.0, 0.0, 0.0});
  add_robot(v, Team::Away, 1, {1.0, 0.0, kPi});
  v.command(Team::Home, 1, go);
  v.command(Team::Away, 1, go);
  bool contact = false;
  for (int k = 0; k < static_cast<int>(2.0 / p.dt); ++k) {
    v.step();
    if (const Event* e = find_event(v, EventKind::RobotContact)) {
      // Each accelerated at 2.5 m/s^2 over half the gap (less Box2D's 2 x 1 cm polygon skin):
      // v = sqrt(2 a s) each, closing at twice that. They rebound a little (restitution 0.1)
      // and touch again, more slowly: a new contact each time.
      const double s = 0.5 * (2.0 - 2.0 * kMouth.x - 0.02);
      const double first = 2.0 * std::sqrt(2.0 * p.robot.max_accel * s);
      if (!contact)
        EXPECT_NEAR(e->closing_speed, first, 0.05);
      else
        EXPECT_LT(e->closing_speed, 0.2 * first);
      contact = true;
      EXPECT_EQ(e->other_team, Team::Away);
    }
    EXPECT_GT(v.robot(Team::Away, 1).x - v.robot(Team::Home, 1).x, 2.0 * kMouth.x - 0.02);
  }
  EXPECT_TRUE(contact);
}

}  // namespace
}  // namespace mslsim::engine::testing
