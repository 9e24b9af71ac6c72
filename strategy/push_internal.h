// Internals shared by the push solvers (not part of the public surface).
#pragma once

#include <cmath>
#include <numbers>

#include "strategy/strategy.h"

namespace mslsim::strategy::detail {

// The forward model with the rotation given as (cos, sin): lets solvers evaluate it at fixed
// angles without trigonometry.
inline Vec2 forward_impact_cs(const Vec2& v1, const Vec2& vr, double c, double s, ImpactModel model,
                              const ImpactCoefficients& k) {
  const double v1x = c * v1.x() - s * v1.y(), v1y = c * v1.y() + s * v1.x();
  const double vrx = c * vr.x() - s * vr.y(), vry = c * vr.y() + s * vr.x();
  double v2x, v2y;
  if (model == ImpactModel::Thesis) {
    v2x = k.e_t * v1x;
    v2y = k.e_n * (vry - v1y);
  } else {
    v2x = vrx + k.e_t * (v1x - vrx);
    v2y = vry - k.e_n * (v1y - vry);
  }
  return {c * v2x + s * v2y, c * v2y - s * v2x};
}

// to_push_frame(v, phi_s).y() with the rotation given as (cos, sin) of phi_s: the same expression.
inline double push_frame_y(const Vec2& v, double c, double s) { return c * v.y() + s * v.x(); }

// ball_arrives(v1, vr, phi_s) with the rotation given as (cos, sin) of phi_s.
inline bool ball_arrives_cs(const Vec2& v1, const Vec2& vr, double c, double s) {
  return push_frame_y(v1, c, s) - push_frame_y(vr, c, s) < 0.0;
}

inline double wrap_two_pi(double a) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  double w = std::fmod(a, kTwoPi);
  if (w < 0.0) w += kTwoPi;
  if (w >= kTwoPi) w -= kTwoPi;
  return w;
}

inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace mslsim::strategy::detail
