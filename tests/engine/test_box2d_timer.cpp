// The b2Timer override (docs/design.md §6) is in effect inside libbox2d itself: Box2D's own step
// profile, timed by b2Timer within the library, reads 0 unless the wall clock is switched on.
#include <gtest/gtest.h>

#include "engine/box2d_baseline.h"
#include "engine/box2d_overrides/box2d_overrides.h"
#include "engine_test_support.h"

namespace mslsim::engine::testing {
namespace {

TEST(Box2dTimer, TheLibrarysTimerIsOverridden) {
  Box2dBaseline bare(default_params());
  double total_off = 0.0;
  for (int k = 0; k < 200; ++k) {
    bare.set_robot_velocity(k % 10, 1.0, 0.5, 0.3);
    bare.step();
    total_off += bare.profile_step_ms();
  }
  EXPECT_EQ(total_off, 0.0);
  set_box2d_wall_clock_timer(true);
  double total_on = 0.0;
  for (int k = 0; k < 2000; ++k) {
    bare.step();
    total_on += bare.profile_step_ms();
  }
  set_box2d_wall_clock_timer(false);
  EXPECT_GT(total_on, 0.0);  // the emulated packaged timer does read the clock
}

}  // namespace
}  // namespace mslsim::engine::testing
