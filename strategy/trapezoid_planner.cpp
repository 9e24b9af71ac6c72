// The trapezoidal planner of §2.2.3: towards rest at a target with its four cases.
#include <algorithm>
#include <cmath>

#include "strategy/strategy.h"

namespace mslsim::strategy {

TrapezoidCommand trapezoid_command(double x, double v, double x_target, double vmax, double amax,
                                   double dt) {
  const double e = x_target - x;
  if (std::abs(e) <= 0.5 * amax * dt * dt && std::abs(v) <= amax * dt) {
    return {TrapezoidCase::Arrived, std::clamp(-v / dt, -amax, amax)};
  }
  const double dir = e >= 0.0 ? 1.0 : -1.0;
  const double along = v * dir;                                     // speed towards the target
  if (along < 0.0) return {TrapezoidCase::Accelerate, dir * amax};  // case 1: moving away
  if (std::abs(v) > vmax) {                                         // case 4: above vmax
    return {TrapezoidCase::OverSpeed, -dir * std::min(amax, (std::abs(v) - vmax) / dt)};
  }
  const double stop = along * along / (2.0 * amax);
  if (stop >= std::abs(e) - along * dt) {  // case 3: brake to reach zero at the target
    return {TrapezoidCase::Decelerate,
            -dir * std::min(amax, along * along / (2.0 * std::max(std::abs(e), 1e-12)))};
  }
  if (along < vmax) return {TrapezoidCase::Accelerate, dir * std::min(amax, (vmax - along) / dt)};
  return {TrapezoidCase::Cruise, 0.0};  // case 2
}

Profile1D plan_trapezoid(double x0, double v0, double x_target, double vmax, double amax) {
  const Limits1D lim{vmax, amax};
  const double T = min_time_1d(x0, v0, x_target, 0.0, lim);
  auto p = plan_at_time_1d(x0, v0, x_target, 0.0, lim, T * (1.0 + 1e-12) + 1e-15);
  if (p) return *p;
  Profile1D none;
  none.x0 = x0;
  none.v0 = v0;
  return none;
}

}  // namespace mslsim::strategy
