// b2Timer overridden (see box2d_timer.h). The simulation never reads these values; only the
// benchmark's opt-in emulation of the packaged timer touches the wall clock.
#include "engine/box2d_timer.h"

#include <sys/time.h>

#include <atomic>

#include <box2d/b2_timer.h>

namespace mslsim::engine {

namespace {
std::atomic<bool> g_wall_clock{false};
}

void set_box2d_wall_clock_timer(bool on) { g_wall_clock.store(on, std::memory_order_relaxed); }

int box2d_timer_override_linked() { return 1; }

}  // namespace mslsim::engine

// The same members as Box2D 2.4's b2_timer.cpp on Linux, gated by the switch above.
b2Timer::b2Timer() : m_start_sec(0), m_start_usec(0) { Reset(); }

void b2Timer::Reset() {
  if (!mslsim::engine::g_wall_clock.load(std::memory_order_relaxed)) return;
  timeval t;
  gettimeofday(&t, nullptr);
  m_start_sec = static_cast<unsigned long long>(t.tv_sec);
  m_start_usec = static_cast<unsigned long long>(t.tv_usec);
}

float b2Timer::GetMilliseconds() const {
  if (!mslsim::engine::g_wall_clock.load(std::memory_order_relaxed)) return 0.0f;
  timeval t;
  gettimeofday(&t, nullptr);
  const double ms = 1000.0 * (static_cast<double>(t.tv_sec) - static_cast<double>(m_start_sec)) +
                    0.001 * (static_cast<double>(t.tv_usec) - static_cast<double>(m_start_usec));
  return static_cast<float>(ms);
}
