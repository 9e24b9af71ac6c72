// Angle helpers shared by the push solvers and rankings.
#include <cmath>
#include <numbers>

#include "strategy/strategy.h"

namespace mslsim::strategy {

double wrap_angle(double a) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  double w = std::remainder(a, kTwoPi);  // [-pi, pi]
  if (w <= -std::numbers::pi) w += kTwoPi;
  return w;
}

double angle_between(const Vec2& a, const Vec2& b) {
  // atan2 of cross and dot: accurate for small and for near-pi angles alike.
  const double cross = a.x() * b.y() - a.y() * b.x();
  return std::atan2(std::abs(cross), a.dot(b));
}

}  // namespace mslsim::strategy
