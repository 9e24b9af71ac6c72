// Angle helpers shared by the push solvers and rankings.
#include <cmath>
#include <numbers>

#include "strategy/strategy.h"

namespace mslsim::strategy {

double wrap_angle(double a) {
  constexpr double kPi = std::numbers::pi, kTwoPi = 2.0 * std::numbers::pi;
  // Fast paths, bit-identical to std::remainder (glibc's is slow, and the push rankings call
  // this per candidate pose): |a| <= pi is its own remainder; for pi < |a| < 2.5 pi the
  // quotient is +-1 and a -+ 2 pi is exact (Sterbenz), as remainder is (a zero keeps the sign
  // of a, as remainder's does).
  const double m = std::abs(a);
  double w = m <= kPi        ? a
             : m < 2.5 * kPi ? (a > 0.0 ? a - kTwoPi : -(m - kTwoPi))
                             : std::remainder(a, kTwoPi);
  if (w <= -std::numbers::pi) w += kTwoPi;
  return w;
}

double angle_between(const Vec2& a, const Vec2& b) {
  // atan2 of cross and dot: accurate for small and for near-pi angles alike.
  const double cross = a.x() * b.y() - a.y() * b.x();
  return std::atan2(std::abs(cross), a.dot(b));
}

}  // namespace mslsim::strategy
