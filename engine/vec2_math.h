// Small 2-D vector helpers for the engine's own maths (internal).
#pragma once

#include <cmath>
#include <numbers>

#include "messages/messages.h"

namespace mslsim::engine {

constexpr Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
constexpr Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
constexpr Vec2 operator-(Vec2 a) { return {-a.x, -a.y}; }
constexpr Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
constexpr Vec2 operator*(Vec2 a, double s) { return {s * a.x, s * a.y}; }
constexpr double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
constexpr double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
inline double norm(Vec2 a) { return std::sqrt(a.x * a.x + a.y * a.y); }  // hypot is slow in glibc
// omega x r for a rotation about z.
constexpr Vec2 cross(double omega, Vec2 r) { return {-omega * r.y, omega * r.x}; }
inline Vec2 rotate(Vec2 a, double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  return {c * a.x - s * a.y, s * a.x + c * a.y};
}

// std::remainder(a, 2 pi), the heading in [-pi, pi], without glibc's slow general path for the
// headings a step actually sees. Bit-identical: for |a| <= pi the remainder is a itself (a
// tie at |a| = pi rounds the quotient to the even 0); for pi < |a| < 2.5 pi the quotient is
// +-1 and a -+ 2 pi is exact (Sterbenz: a and 2 pi are within a factor 2), as remainder is;
// an exact zero keeps the sign of a, as remainder's does.
inline double remainder_two_pi(double a) {
  constexpr double kPi = std::numbers::pi, kTwoPi = 2.0 * std::numbers::pi;
  const double m = std::abs(a);
  if (m <= kPi) return a;
  if (m < 2.5 * kPi) return a > 0.0 ? a - kTwoPi : -(m - kTwoPi);  // -2 pi -> -0, as remainder
  return std::remainder(a, kTwoPi);
}

}  // namespace mslsim::engine
