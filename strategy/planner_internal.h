// Internals of the 1D planners (not part of the public surface).
#pragma once

#include "strategy/strategy.h"

namespace mslsim::strategy::detail {

// Every velocity profile from v0 to v1 in time T with |a| <= a and |v| <= vm (a start above vm
// braking at once) lies between lower(t) and upper(t); clamp(vc, lower, upper) is the one
// with cruise speed vc, and its distance grows monotonically with vc.
struct Envelope {
  static constexpr int kMaxBreakpoints = 2 + 21;
  double v0, v1, vm, a, T;
  Envelope(double v0, double v1, const Limits1D& lim, double T);
  double velocity(double vc, double t) const;
  int breakpoints(double vc, double* out) const;
  double distance(double vc) const;
  Profile1D profile(double x0, double vc) const;
};

bool degenerate_limits(const Limits1D& lim);

}  // namespace mslsim::strategy::detail
