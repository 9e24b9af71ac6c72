// The Box2D overrides (README.md beside this file): definitions of some of libbox2d 2.4.1's own
// functions in our program, which the dynamic linker then gives the library's own calls. Each
// skips work whose answer is certain, or (b2Timer) work nobody reads, so that the simulation's
// results are the same with or without them. They are built only where CMake found the shared
// libbox2d 2.4.1 they were written for (MSLSIM_BOX2D_OVERRIDES); elsewhere this surface stays,
// and reports that nothing is overridden.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

namespace mslsim::engine {

// Whether the overrides are built into this program (CMake's MSLSIM_BOX2D_OVERRIDES).
bool box2d_overrides_built();

// Referenced by World and the Box2D baseline so that the overrides' object files are linked (a
// static library's object file is linked only when something refers to it).
int box2d_overrides_linked();

// Debian's libbox2d times every step with gettimeofday (b2Timer, profiling only), a large
// part of a step (docs/design.md §6; the share in README.md here). The overridden b2Timer does
// nothing by default; for the benchmark only, the packaged behaviour (reading the wall clock) can
// be switched back on to measure the gain. Without the overrides the library's timer always reads
// the clock, and this switch does nothing.
void set_box2d_wall_clock_timer(bool on);

// The overridden functions, each counted on every call (box2d_override_calls).
enum class Box2dOverride : std::uint8_t {
  TimerConstructor,         // b2Timer::b2Timer
  TimerReset,               // b2Timer::Reset
  TimerGetMilliseconds,     // b2Timer::GetMilliseconds
  PolygonComputeAabb,       // b2PolygonShape::ComputeAABB
  FixtureSynchronize,       // b2Fixture::Synchronize
  BodySynchronizeFixtures,  // b2Body::SynchronizeFixtures
  TimeOfImpact,             // b2TimeOfImpact
  CollidePolygons,          // b2CollidePolygons
  CollideEdgeAndPolygon,    // b2CollideEdgeAndPolygon
};
inline constexpr int kBox2dOverrides = 9;

// The overridden symbol's C++ name, as in the table of README.md.
std::string_view box2d_override_name(Box2dOverride which);

// One override's calls on this thread: `decided` are those it answered by itself (its shortcut:
// no broad-phase move, no fixture synchronised, "separated", no manifold point); the others did
// the library's work (its own definition called, or its own code path taken). The timer's
// members and b2PolygonShape::ComputeAABB have no such choice (a no-op; the library's bounds,
// always computed here): their `decided` stays 0.
struct Box2dOverrideCalls {
  std::uint64_t calls = 0;
  std::uint64_t decided = 0;
};
using Box2dOverrideCounts = std::array<Box2dOverrideCalls, kBox2dOverrides>;

// This thread's counts since it started (all zero without the overrides). Plain thread-local
// counters: no lock, no shared cache line, one add each.
Box2dOverrideCounts box2d_override_calls();

}  // namespace mslsim::engine
