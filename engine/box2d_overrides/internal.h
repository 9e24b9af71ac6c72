// What the override files share (internal to engine/box2d_overrides): the benchmark's wall-clock
// switch, and each file's reader of its call counters, which is also its link anchor.
#pragma once

#include <atomic>

#include "engine/box2d_overrides/box2d_overrides.h"

namespace mslsim::engine::box2d_overrides {

// The benchmark's switch (set_box2d_wall_clock_timer): false, the overridden b2Timer is a no-op.
extern std::atomic<bool> wall_clock;

// Each override file keeps its counters in its own `thread_local constinit` variables (no dynamic
// initialisation and defined in the same file: each bump is one add at a fixed offset of the
// thread's block, no call, no lock) and copies this thread's into `out` here.
void read_timer_calls(Box2dOverrideCounts& out);
void read_fixture_boxes_calls(Box2dOverrideCounts& out);
void read_time_of_impact_calls(Box2dOverrideCounts& out);
void read_collide_calls(Box2dOverrideCounts& out);

}  // namespace mslsim::engine::box2d_overrides
