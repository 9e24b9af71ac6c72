// Reversed impact model for the static push (Vr = 0): the lookup table of §3.3.2.3 and an
// exact solution.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "strategy/push_internal.h"
#include "strategy/strategy.h"

namespace mslsim::strategy {
namespace {

// A ball arriving at incidence theta (from the normal) is sent off at a signed push angle
// psi = -(theta + atan(k tan theta)), k = e_t / e_n, both models agreeing when Vr = 0.
// Solving tan(-psi - theta) = k tan(theta) for t = tan(theta) gives the quadratic
// k sin(g) t^2 + (1 + k) cos(g) t - sin(g) = 0 with g = -psi; the root of g's sign is taken
// in its cancellation-free form.
double incidence_exact(double psi, double k) {
  const double g = std::abs(psi);
  const double s = std::sin(g), c = std::cos(g);
  const double q = std::sqrt((1.0 + k) * (1.0 + k) * c * c + 4.0 * k * s * s);
  double t;
  if (c >= 0.0) {
    t = 2.0 * s / ((1.0 + k) * c + q);
  } else {
    t = (q - (1.0 + k) * c) / (2.0 * k * s);
  }
  const double theta = std::atan(t);
  return psi > 0.0 ? -theta : theta;
}

PushSolution static_solution(const Vec2& v1, const Vec2& v2_direction, double theta,
                             const ImpactCoefficients& coeffs) {
  PushSolution out;
  // The incoming ball in the push frame is |v1| (sin theta, -cos theta), at angle theta - pi/2.
  out.phi_s = detail::wrap_two_pi(theta - std::numbers::pi / 2.0 - std::atan2(v1.y(), v1.x()));
  out.vr = Vec2::Zero();
  // One rotation for the impact, the separation and the arrival (forward_impact, to_push_frame
  // and ball_arrives each took the cosine and sine of phi_s again): the same expressions.
  const double c = std::cos(out.phi_s), s = std::sin(out.phi_s);
  out.v2 = detail::forward_impact_cs(v1, out.vr, c, s, ImpactModel::Thesis, coeffs);
  out.direction_error = angle_between(out.v2, v2_direction);
  out.ball_separates = detail::push_frame_y(out.v2, c, s) > 0.0;
  out.feasible = detail::ball_arrives_cs(v1, out.vr, c, s) && out.ball_separates;
  if (!out.feasible)
    out.reason = "the requested direction needs a grazing impact (push angle near pi)";
  return out;
}

bool valid_static_request(const Vec2& v1, const Vec2& v2_direction, PushSolution& out) {
  if (!(v1.norm() > 0.0) || !(v2_direction.norm() > 0.0)) {
    out.reason = "static push needs a moving ball and a non-zero outgoing direction";
    return false;
  }
  return true;
}

}  // namespace

PushSolution solve_static_push(const Vec2& v1, const Vec2& v2_direction,
                               const ImpactCoefficients& coeffs) {
  PushSolution out;
  if (!valid_static_request(v1, v2_direction, out)) return out;
  const double psi = push_angle(v1, v2_direction);
  return static_solution(v1, v2_direction, incidence_exact(psi, coeffs.e_t / coeffs.e_n), coeffs);
}

StaticPushLut::StaticPushLut(const ImpactCoefficients& coeffs, double step) : coeffs_(coeffs) {
  if (!(step > 0.0) || step > 0.5)
    throw std::invalid_argument("StaticPushLut: step must be in (0, 0.5]");
  // Apply the forward model to unit balls of every incidence in (-pi/2, pi/2) at `step`.
  const double half = std::numbers::pi / 2.0;
  const int n = static_cast<int>(std::floor(2.0 * half / step));
  for (int i = n - 1; i >= 1; --i) {  // decreasing incidence = increasing push angle
    const double theta = -half + i * step;
    const Vec2 v1p(std::sin(theta), -std::cos(theta));
    const Vec2 v2p = forward_impact(v1p, Vec2::Zero(), 0.0, ImpactModel::Thesis, coeffs);
    incidences_.push_back(theta);
    push_angles_.push_back(push_angle(v1p, v2p));
  }
}

double StaticPushLut::incidence_for(double signed_push_angle) const {
  const auto it = std::lower_bound(push_angles_.begin(), push_angles_.end(), signed_push_angle);
  if (it == push_angles_.begin()) return incidences_.front();
  if (it == push_angles_.end()) return incidences_.back();
  const std::size_t i = static_cast<std::size_t>(it - push_angles_.begin());
  const double f =
      (signed_push_angle - push_angles_[i - 1]) / (push_angles_[i] - push_angles_[i - 1]);
  return incidences_[i - 1] + f * (incidences_[i] - incidences_[i - 1]);
}

PushSolution StaticPushLut::solve(const Vec2& v1, const Vec2& v2_direction) const {
  PushSolution out;
  if (!valid_static_request(v1, v2_direction, out)) return out;
  return static_solution(v1, v2_direction, incidence_for(push_angle(v1, v2_direction)), coeffs_);
}

}  // namespace mslsim::strategy
