// Piecewise constant-acceleration 1D profiles and the bang-bang planner with |v| <= vmax,
// |a| <= amax (§6.2): minimum time in closed form, and any given time through the envelope
// v(t) = clamp(vc, lower(t), upper(t)) of every feasible velocity profile.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "strategy/planner_internal.h"
#include "strategy/strategy.h"

namespace mslsim::strategy {

double Profile1D::duration() const {
  double t = 0.0;
  for (const auto& p : pieces) t += p.duration;
  return t;
}

void Profile1D::evaluate(double t, double& x, double& v, double& a) const {
  x = x0;
  v = v0;
  a = 0.0;
  double left = std::max(t, 0.0);
  for (const auto& p : pieces) {
    const double dt = std::min(left, p.duration);
    x += v * dt + 0.5 * p.accel * dt * dt;
    v += p.accel * dt;
    a = p.accel;
    left -= dt;
    if (left <= 0.0) return;
  }
  x += v * left;  // past the end: the final velocity continues
  a = 0.0;
}

namespace detail {
namespace {

struct Line {
  double c;  // value at t = 0
  double s;  // slope
  double at(double t) const { return c + s * t; }
};

}  // namespace

Envelope::Envelope(double v0_, double v1_, const Limits1D& lim, double T_)
    : v0(v0_), v1(v1_), vm(lim.vmax), a(lim.amax), T(T_) {}

double Envelope::velocity(double vc, double t) const {
  const double upper = std::min({v0 + a * t, v1 + a * (T - t), std::max(vm, v0 - a * t)});
  const double lower = std::max({v0 - a * t, v1 - a * (T - t), std::min(-vm, v0 + a * t)});
  return std::max(lower, std::min(vc, upper));
}

int Envelope::breakpoints(double vc, double* out) const {
  const std::array<Line, 7> lines{
      {{v0, a}, {v0, -a}, {v1 + a * T, -a}, {v1 - a * T, a}, {vm, 0.0}, {-vm, 0.0}, {vc, 0.0}}};
  int n = 0;
  out[n++] = 0.0;
  out[n++] = T;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    for (std::size_t j = i + 1; j < lines.size(); ++j) {
      const double ds = lines[i].s - lines[j].s;
      if (ds == 0.0) continue;
      const double t = (lines[j].c - lines[i].c) / ds;
      if (t > 0.0 && t < T) out[n++] = t;
    }
  }
  std::sort(out, out + n);
  return n;
}

double Envelope::distance(double vc) const {
  double ts[kMaxBreakpoints];
  const int n = breakpoints(vc, ts);
  double d = 0.0;
  double prev_v = velocity(vc, ts[0]);
  for (int k = 1; k < n; ++k) {
    const double v = velocity(vc, ts[k]);
    d += 0.5 * (prev_v + v) * (ts[k] - ts[k - 1]);  // exact: v is linear between breakpoints
    prev_v = v;
  }
  return d;
}

Profile1D Envelope::profile(double x0, double vc) const {
  double ts[kMaxBreakpoints];
  const int n = breakpoints(vc, ts);
  Profile1D p;
  p.x0 = x0;
  p.v0 = v0;
  // Breakpoints closer than this are merged: a velocity difference over a vanishing interval
  // would turn rounding into a spurious acceleration.
  const double min_dt = 1e-9 * (1.0 + T);
  double prev_t = 0.0, prev_v = v0;
  for (int k = 1; k < n; ++k) {
    const bool last_point = k == n - 1;
    const double dt = ts[k] - prev_t;
    if (dt < min_dt && !last_point) continue;
    if (dt <= 0.0) break;
    const double v = last_point ? v1 : velocity(vc, ts[k]);
    const double acc = std::clamp((v - prev_v) / dt, -a, a);
    if (!p.pieces.empty() && std::abs(p.pieces.back().accel - acc) <= 1e-9 * a) {
      p.pieces.back().duration += dt;  // collinear with the previous piece
    } else {
      p.pieces.push_back({dt, acc});
    }
    prev_t = ts[k];
    prev_v = v;
  }
  return p;
}

bool degenerate_limits(const Limits1D& lim) { return !(lim.vmax > 0.0) || !(lim.amax > 0.0); }

}  // namespace detail

double min_time_1d(double x0, double v0, double x1, double v1, const Limits1D& lim) {
  const double inf = std::numeric_limits<double>::infinity();
  if (detail::degenerate_limits(lim)) return (x0 == x1 && v0 == 0.0 && v1 == 0.0) ? 0.0 : inf;
  const double vm = lim.vmax, a = lim.amax;
  if (std::abs(v1) > vm * (1.0 + 1e-12)) return inf;
  double x = x0, v = v0, t = 0.0;
  if (std::abs(v) > vm) {  // case 4 of §2.2.3: brake to vmax first
    const double target = std::copysign(vm, v);
    const double tb = std::abs(v - target) / a;
    x += 0.5 * (v + target) * tb;
    v = target;
    t = tb;
  }
  double d = x1 - x, w = v1;
  const double d_direct = 0.5 * (v + w) * std::abs(w - v) / a;
  if (d < d_direct) {  // mirror: the profile starts by braking / accelerating backwards
    d = -d;
    v = -v;
    w = -w;
  }
  const double vp = std::sqrt(std::max(0.0, (2.0 * a * d + v * v + w * w) / 2.0));
  if (vp <= vm) return t + (2.0 * vp - v - w) / a;
  const double d_ramps = (2.0 * vm * vm - v * v - w * w) / (2.0 * a);
  return t + (2.0 * vm - v - w) / a + (d - d_ramps) / vm;
}

bool feasible_at_time_1d(double x0, double v0, double x1, double v1, const Limits1D& lim,
                         double T) {
  const double d = x1 - x0;
  const double scale = 1.0 + std::abs(d) + std::abs(v0) * T + std::abs(v1) * T;
  const double tol = 1e-9 * scale;
  if (!(T >= 0.0)) return false;
  if (detail::degenerate_limits(lim)) return std::abs(d) <= tol && v0 == 0.0 && v1 == 0.0;
  if (std::abs(v1) > lim.vmax * (1.0 + 1e-12)) return false;
  if (T * lim.amax < std::abs(v1 - v0) - 1e-12 * (1.0 + std::abs(v1 - v0))) return false;
  const detail::Envelope env(v0, std::clamp(v1, -lim.vmax, lim.vmax), lim, T);
  return env.distance(-lim.vmax) <= d + tol && env.distance(lim.vmax) >= d - tol;
}

std::optional<Profile1D> plan_at_time_1d(double x0, double v0, double x1, double v1,
                                         const Limits1D& lim, double T) {
  if (!feasible_at_time_1d(x0, v0, x1, v1, lim, T)) return std::nullopt;
  if (detail::degenerate_limits(lim)) {
    Profile1D p;
    p.x0 = x0;
    p.v0 = 0.0;
    if (T > 0.0) p.pieces.push_back({T, 0.0});
    return p;
  }
  // The envelope's Lipschitz bound needs T >= |v1 - v0| / a exactly.
  const double Tn = std::max(T, std::abs(v1 - v0) / lim.amax);
  const detail::Envelope env(v0, std::clamp(v1, -lim.vmax, lim.vmax), lim, Tn);
  const double d = x1 - x0;
  double lo = -lim.vmax, hi = lim.vmax;
  for (int i = 0; i < 200 && hi - lo > 1e-15 * (1.0 + lim.vmax); ++i) {
    const double mid = 0.5 * (lo + hi);
    if (env.distance(mid) < d) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return env.profile(x0, 0.5 * (lo + hi));
}

}  // namespace mslsim::strategy
