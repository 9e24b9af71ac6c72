// Forward COR impact models (§3.3.2.3, (3.7)-(3.14), docs/design.md §4).
#include <cmath>

#include "strategy/strategy.h"

namespace mslsim::strategy {

Vec2 to_push_frame(const Vec2& v, double phi_s) {
  // (3.7)/(3.8): a rotation by +phi_s.
  const double c = std::cos(phi_s), s = std::sin(phi_s);
  return {c * v.x() - s * v.y(), c * v.y() + s * v.x()};
}

Vec2 from_push_frame(const Vec2& v_p, double phi_s) {
  const double c = std::cos(phi_s), s = std::sin(phi_s);
  return {c * v_p.x() + s * v_p.y(), c * v_p.y() - s * v_p.x()};
}

Vec2 forward_impact(const Vec2& v1, const Vec2& vr, double phi_s, ImpactModel model,
                    const ImpactCoefficients& coeffs) {
  const Vec2 v1p = to_push_frame(v1, phi_s);
  const Vec2 vrp = to_push_frame(vr, phi_s);
  Vec2 v2p;
  if (model == ImpactModel::Thesis) {
    // (3.13), (3.14) as printed: the robot's tangential speed has no influence.
    v2p = {coeffs.e_t * v1p.x(), coeffs.e_n * (vrp.y() - v1p.y())};
  } else {
    // Newton restitution of the velocity relative to a heavy moving surface, the same law for
    // the tangential part (the engine's truth applies exactly this at the contact point).
    v2p = {vrp.x() + coeffs.e_t * (v1p.x() - vrp.x()), vrp.y() - coeffs.e_n * (v1p.y() - vrp.y())};
  }
  return from_push_frame(v2p, phi_s);
}

bool ball_arrives(const Vec2& v1, const Vec2& vr, double phi_s) {
  return to_push_frame(v1, phi_s).y() - to_push_frame(vr, phi_s).y() < 0.0;
}

}  // namespace mslsim::strategy
