// b2Timer overridden (box2d_overrides.h: set_box2d_wall_clock_timer). The simulation never reads
// these values; only the benchmark's opt-in emulation of the packaged timer touches the wall clock.
#include <sys/time.h>

#include <cstdint>

#include <box2d/b2_timer.h>

#include "engine/box2d_overrides/internal.h"

namespace {
// This thread's calls of each member (internal.h).
thread_local constinit std::uint64_t constructor_calls = 0, reset_calls = 0, read_calls = 0;
bool wall_clock_on() {
  return mslsim::engine::box2d_overrides::wall_clock.load(std::memory_order_relaxed);
}
}  // namespace

namespace mslsim::engine::box2d_overrides {
// The timer has no shortcut to count: with the wall clock off every call is a no-op.
void read_timer_calls(Box2dOverrideCounts& out) {
  out[static_cast<int>(Box2dOverride::TimerConstructor)].calls = constructor_calls;
  out[static_cast<int>(Box2dOverride::TimerReset)].calls = reset_calls;
  out[static_cast<int>(Box2dOverride::TimerGetMilliseconds)].calls = read_calls;
}
}  // namespace mslsim::engine::box2d_overrides

// The same members as Box2D 2.4's b2_timer.cpp on Linux, gated by the switch.
b2Timer::b2Timer() : m_start_sec(0), m_start_usec(0) {
  ++constructor_calls;
  Reset();
}

void b2Timer::Reset() {
  ++reset_calls;
  if (!wall_clock_on()) return;
  timeval t;
  gettimeofday(&t, nullptr);
  m_start_sec = static_cast<unsigned long long>(t.tv_sec);
  m_start_usec = static_cast<unsigned long long>(t.tv_usec);
}

float b2Timer::GetMilliseconds() const {
  ++read_calls;
  if (!wall_clock_on()) return 0.0f;
  timeval t;
  gettimeofday(&t, nullptr);
  const double ms = 1000.0 * (static_cast<double>(t.tv_sec) - static_cast<double>(m_start_sec)) +
                    0.001 * (static_cast<double>(t.tv_usec) - static_cast<double>(m_start_usec));
  return static_cast<float>(ms);
}
