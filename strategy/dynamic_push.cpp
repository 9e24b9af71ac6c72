// Reversed impact model for the dynamic push: (3.19)-(3.25), docs/design.md §4.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "strategy/push_internal.h"
#include "strategy/strategy.h"

namespace mslsim::strategy {

PushSolution solve_dynamic_push(const Vec2& v1, const Vec2& v2, ImpactModel model,
                                const ImpactCoefficients& coeffs) {
  PushSolution out;
  // (3.19): cos(phi) A = sin(phi) B. (3.20), with V2_xg^2 under the root, has the two roots
  // -2 atan((B +- sqrt(A^2 + B^2)) / A); they are atan2(A, B) and atan2(A, B) + pi.
  const double A = v2.x() - coeffs.e_t * v1.x();
  const double B = v2.y() - coeffs.e_t * v1.y();
  const double R = std::hypot(A, B);
  const double scale = std::max({v1.norm(), v2.norm(), 1e-300});
  if (!(R > 1e-12 * scale)) {
    out.reason =
        "v2 equals e_t * v1: every surface rotation matches the tangential law, none is determined";
    out.v2 = v2;
    return out;
  }
  const double base = std::atan2(A, B);
  for (int root = 0; root < 2; ++root) {
    const double phi = detail::wrap_two_pi(base + root * std::numbers::pi);
    const double c = std::cos(phi), s = std::sin(phi);
    const double v1yp = detail::push_frame_y(v1, c, s);
    const double v2yp = detail::push_frame_y(v2, c, s);
    // Normal law solved for Vr_yp, with Vr_xp = 0 (3.22): (3.21) for `thesis`, rigid-body
    // restitution V2_yp = Vr_yp - e_n (V1_yp - Vr_yp) for `rigid`.
    const double vryp = model == ImpactModel::Thesis
                            ? v2yp / coeffs.e_n + v1yp
                            : (v2yp + coeffs.e_n * v1yp) / (1.0 + coeffs.e_n);
    if (!(v1yp - vryp < -1e-12 * scale)) continue;  // the ball must arrive on the surface's side
    out.feasible = true;
    out.phi_s = phi;
    out.vr = {s * vryp, c * vryp};  // (3.24), (3.25): Vr = R(-phi) (0, Vr_yp)
    out.v2 = detail::forward_impact_cs(v1, out.vr, c, s, model, coeffs);
    out.direction_error = v2.norm() > 0.0 ? angle_between(out.v2, v2) : 0.0;
    out.ball_separates = v2yp > vryp;
    return out;
  }
  out.reason = "the ball would graze the surface: no rotation lets it arrive on the surface's side";
  out.phi_s = detail::wrap_two_pi(base);
  out.v2 = v2;
  return out;
}

Vec2 required_outgoing(const Vec2& poi, const Vec2& target, double speed) {
  const Vec2 d = target - poi;  // (3.17)
  const double n = d.norm();
  return n > 0.0 ? Vec2(d * (speed / n)) : Vec2(Vec2::Zero());  // (3.18)
}

double angular_offset(double offset, double distance) {
  return std::atan(offset / distance);
}  // (3.26)

double push_angle(const Vec2& v1, const Vec2& v2) {
  return wrap_angle(std::atan2(v2.y(), v2.x()) - std::atan2(-v1.y(), -v1.x()));
}

}  // namespace mslsim::strategy
