// Debian's libbox2d times every step with gettimeofday (b2Timer, profiling only): about 40% of
// a step (DESIGN §6). The engine defines b2Timer's three members itself (box2d_timer.cpp),
// which overrides the library's at link time and changes no result. For the benchmark only,
// the packaged behaviour (reading the wall clock) can be switched back on to measure the gain.
#pragma once

namespace mslsim::engine {

// Default false: b2Timer is a no-op. true: it reads the wall clock as libbox2d does.
void set_box2d_wall_clock_timer(bool on);

// Referenced by World so that the override's object file is always linked.
int box2d_timer_override_linked();

}  // namespace mslsim::engine
