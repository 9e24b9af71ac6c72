// Push-surface angle for a given robot velocity (§3.3.2.3): Algorithm 3.1 and an exact search.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "strategy/push_internal.h"
#include "strategy/strategy.h"

namespace mslsim::strategy {
namespace {

constexpr double kPi = std::numbers::pi;

// Turn the forward model's pi-periodic answer into a surface on the ball's side and fill in
// the solution's facts. (c, s) = (cos phi, sin phi), so no trigonometry is repeated.
PushSolution finish(const PushAngleRequest& r, double phi, double c, double s) {
  PushSolution out;
  auto normal = [&](const Vec2& v) { return c * v.y() + s * v.x(); };  // push-frame y, (3.8)
  if (!(normal(r.v1) - normal(r.vr) < 0.0)) {                          // the other side: phi + pi
    phi += kPi;
    c = -c;
    s = -s;
  }
  out.phi_s = detail::wrap_two_pi(phi);
  out.vr = r.vr;
  out.v2 = detail::forward_impact_cs(r.v1, r.vr, c, s, r.model, r.coeffs);
  out.direction_error = out.v2.norm() > 0.0 ? angle_between(out.v2, r.v2) : kPi;
  out.ball_separates = normal(out.v2) > normal(r.vr);
  const bool arrives = normal(r.v1) - normal(r.vr) < 0.0;
  out.feasible = arrives && out.direction_error <= r.max_direction_error;
  if (!arrives) {
    out.reason =
        "the ball does not move towards the surface at any rotation (relative velocity zero)";
  } else if (!out.feasible) {
    out.reason =
        "no surface rotation sends the ball in the requested direction at this robot velocity";
  }
  return out;
}

PushSolution finish(const PushAngleRequest& r, double phi) {
  return finish(r, phi, std::cos(phi), std::sin(phi));
}

// Algorithm 3.1 over [0, pi) with `smallestDiff = angleDiff` restored.
double brute_force_angle(const PushAngleRequest& r) {
  double smallest_diff = std::numeric_limits<double>::infinity();
  double smallest_angle = 0.0;
  const long n = static_cast<long>(std::ceil(kPi / r.step));
  for (long i = 0; i < n; ++i) {
    const double angle = static_cast<double>(i) * r.step;
    if (angle >= kPi) break;
    const Vec2 v2 =
        detail::forward_impact_cs(r.v1, r.vr, std::cos(angle), std::sin(angle), r.model, r.coeffs);
    const double diff = angle_between(r.v2, v2);
    if (diff < smallest_diff) {
      smallest_diff = diff;
      smallest_angle = angle;
    }
  }
  return smallest_angle;
}

// Angle error of the forward model's direction at phi.
double direction_error_at(const PushAngleRequest& r, double phi) {
  const Vec2 v2 =
      detail::forward_impact_cs(r.v1, r.vr, std::cos(phi), std::sin(phi), r.model, r.coeffs);
  return std::atan2(std::abs(detail::cross(r.v2, v2)), r.v2.dot(v2));
}

// No exact match exists: minimise the angle error by a scan and golden-section refinement.
double closest_angle(const PushAngleRequest& r) {
  constexpr int kScan = 90;
  int best = 0;
  double best_err = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kScan; ++i) {
    const double e = direction_error_at(r, kPi * i / kScan);
    if (e < best_err) {
      best_err = e;
      best = i;
    }
  }
  double lo = kPi * (best - 1) / kScan, hi = kPi * (best + 1) / kScan;
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
  double fa = direction_error_at(r, a), fb = direction_error_at(r, b);
  while (hi - lo > 1e-10) {
    if (fa < fb) {
      hi = b, b = a, fb = fa, a = hi - g * (hi - lo), fa = direction_error_at(r, a);
    } else {
      lo = a, a = b, fa = fb, b = lo + g * (hi - lo), fb = direction_error_at(r, b);
    }
  }
  return 0.5 * (lo + hi);
}

// Both impact models are linear in the push-frame rotation, so the outgoing velocity is
// P + Q cos(2 phi) + S sin(2 phi) with constant vectors fitted from phi = 0, pi/4, pi/2. The
// cross product with the wanted direction is then a + rho cos(2 phi - delta): its roots are
// closed-form and exact up to rounding.
PushSolution exact_search(const PushAngleRequest& r) {
  const double h = std::numbers::sqrt2 / 2.0;
  const Vec2 f0 = detail::forward_impact_cs(r.v1, r.vr, 1.0, 0.0, r.model, r.coeffs);
  const Vec2 f45 = detail::forward_impact_cs(r.v1, r.vr, h, h, r.model, r.coeffs);
  const Vec2 f90 = detail::forward_impact_cs(r.v1, r.vr, 0.0, 1.0, r.model, r.coeffs);
  const Vec2 P = 0.5 * (f0 + f90), Q = 0.5 * (f0 - f90), S = f45 - P;
  const Vec2& d = r.v2;
  const double a = detail::cross(d, P), b = detail::cross(d, Q), c = detail::cross(d, S);
  const double rho = std::sqrt(b * b + c * c);
  if (rho > 0.0 && std::abs(a) <= rho * (1.0 + 1e-12)) {
    // u = 2 phi = delta +- w with cos(delta), sin(delta) = (b, c) / rho and cos(w) = -a / rho:
    // the candidates' cosines and sines follow without trigonometry.
    const double cd = b / rho, sd = c / rho;
    const double cw = std::clamp(-a / rho, -1.0, 1.0), sw = std::sqrt(std::max(0.0, 1.0 - cw * cw));
    bool have = false;
    double best_c = 1.0, best_s = 0.0, best_key = 0.0;
    for (double sign : {1.0, -1.0}) {
      const double cu = cd * cw - sd * sign * sw, su = sd * cw + cd * sign * sw;
      // The root of the cross product must point along d, not against it.
      if (!((P + Q * cu + S * su).dot(d) > 0.0)) continue;
      // cos and sin of phi = u / 2 (half-angle; the model is pi-periodic, any branch will do).
      double ch = std::sqrt(std::max(0.0, 0.5 * (1.0 + cu)));
      double sh = std::copysign(std::sqrt(std::max(0.0, 0.5 * (1.0 - cu))), su);
      const Vec2 rel = r.vr - r.v1;
      double approach = ch * rel.y() + sh * rel.x();  // (Vr - V1) along the normal, (3.8)
      if (approach < 0.0) {  // the ball arrives on the other side: phi + pi
        ch = -ch, sh = -sh, approach = -approach;
      }
      if (!(approach > 0.0)) continue;
      const Vec2 v2 = detail::forward_impact_cs(r.v1, r.vr, ch, sh, r.model, r.coeffs);
      const bool separates = ch * (v2 - r.vr).y() + sh * (v2 - r.vr).x() > 0.0;
      // Two exact rotations: prefer one where the ball separates, then the squarer impact.
      const double key = (separates ? 1e300 : 0.0) + approach;
      if (!have || key > best_key) {
        have = true;
        best_c = ch, best_s = sh, best_key = key;
      }
    }
    if (have) {
      PushSolution sol = finish(r, std::atan2(best_s, best_c), best_c, best_s);
      if (sol.feasible) return sol;
    }
  }
  return finish(r, closest_angle(r));
}

}  // namespace

PushSolution solve_push_angle(const PushAngleRequest& request) {
  if (!(request.v2.norm() > 0.0)) {
    PushSolution out;
    out.reason = "the outgoing direction v2 is zero";
    return out;
  }
  if (request.method == PushAngleMethod::Brute) return finish(request, brute_force_angle(request));
  return exact_search(request);
}

}  // namespace mslsim::strategy
