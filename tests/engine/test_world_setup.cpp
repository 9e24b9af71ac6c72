// The world's set-up (engine/world_setup.cpp): inconsistent parameters, bad robot ids and
// non-finite placements are rejected, non-finite commands stop the robot, and a world of both
// field presets starts with every robot waiting in the safety border.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "engine_test_support.h"

namespace mslsim::engine::testing {
namespace {

TEST(WorldSetup, TheWorldRejectsInconsistentParamsAndBadIds) {
  EngineParams p = default_params();
  p.dt = 0.0;
  EXPECT_THROW(World(p, 1), std::invalid_argument);
  World w(default_params(), 1);
  EXPECT_THROW(w.command(Team::Home, 0, DriveCommand{}), std::out_of_range);
  EXPECT_THROW((void)w.robot(Team::Away, 6), std::out_of_range);
  EXPECT_THROW(w.place_ball(std::nan(""), 0.0), std::invalid_argument);
  EXPECT_THROW(w.place_robot(Team::Home, 1, {0.0, std::numeric_limits<double>::infinity(), 0.0}),
               std::invalid_argument);
  // Non-finite commands are treated as a stop, never passed on to the physics.
  DriveCommand bad;
  bad.vx = std::nan("");
  bad.omega = std::numeric_limits<double>::infinity();
  bad.kick = true;
  bad.kick_speed = std::nan("");
  w.command(Team::Home, 1, bad);
  for (int k = 0; k < 10; ++k) w.step();
  EXPECT_TRUE(std::isfinite(w.robot(Team::Home, 1).x));
  EXPECT_EQ(w.robot(Team::Home, 1).vx, 0.0);
}

TEST(WorldSetup, AWorldStepsWithEveryRobotAndBothPresets) {
  for (const char* preset : {"msl2024", "msl2016"}) {
    Config c = Config::defaults();
    c.set(std::string("field.preset=") + preset);
    World w(engine_params(c), 1);
    for (int k = 0; k < 100; ++k) w.step();
    ASSERT_EQ(w.state().robots.size(), 10u);
    // Waiting robots stand in the safety border, outside the touch line.
    for (const RobotState& r : w.state().robots) {
      EXPECT_LT(r.x, -w.field().half_width());
      EXPECT_GT(r.x, -w.field().half_width() - w.field().border);
    }
  }
}

}  // namespace
}  // namespace mslsim::engine::testing
