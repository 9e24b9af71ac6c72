// §6.2: the planner the thesis could not finish. Reach a position and velocity (and heading
// and rotation speed) at a given time, or as early as possible, with |v| <= vmax and
// |a| <= amax as norm bounds. x and y get the speed and acceleration bounds
// (cos alpha, sin alpha) * (vmax, amax), so any pair of axis profiles respects the norms; alpha
// is searched for the earliest common time (Purwin & D'Andrea 2005), and the faster axis is
// re-planned to arrive exactly then.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "strategy/strategy.h"

namespace mslsim::strategy {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kHalfPi = std::numbers::pi / 2.0;

struct Axis {
  double x0, v0, x1, v1;
  Limits1D lim;
  double min_time() const { return min_time_1d(x0, v0, x1, v1, lim); }
  bool feasible(double T) const { return feasible_at_time_1d(x0, v0, x1, v1, lim, T); }
  std::optional<Profile1D> plan(double T) const { return plan_at_time_1d(x0, v0, x1, v1, lim, T); }
};

struct Split {
  Axis x, y;
};

Split split_for(const MotionState& from, const MotionState& to, double vmax, double amax, double alpha) {
  const double c = alpha >= kHalfPi ? 0.0 : std::cos(alpha), s = alpha <= 0.0 ? 0.0 : std::sin(alpha);
  return {{from.pos.x(), from.vel.x(), to.pos.x(), to.vel.x(), {vmax * c, amax * c}},
          {from.pos.y(), from.vel.y(), to.pos.y(), to.vel.y(), {vmax * s, amax * s}}};
}

// The first time >= T at which the axis can arrive exactly (feasible times may have a gap).
double next_feasible(const Axis& axis, double T) {
  if (axis.feasible(T)) return T;
  double lo = T, step = std::max(1e-3, 0.05 * T);
  double hi = T + step;
  while (!axis.feasible(hi)) {
    lo = hi;
    step *= 2.0;
    hi += step;
    if (hi > T + 1e4) return kInf;
  }
  for (int i = 0; i < 80 && hi - lo > 1e-12 * (1.0 + hi); ++i) {
    const double mid = 0.5 * (lo + hi);
    (axis.feasible(mid) ? hi : lo) = mid;
  }
  return hi;
}

// The earliest time both axes can arrive together for this split.
double common_time(const Split& s) {
  double T = std::max(s.x.min_time(), s.y.min_time());
  for (int i = 0; i < 8 && std::isfinite(T); ++i) {
    const double tx = next_feasible(s.x, T);
    const double ty = next_feasible(s.y, tx);
    if (ty == tx) return T = tx;
    T = ty;
  }
  return kInf;
}

// Whether the norm bounds can hold at both ends for this split (the box must contain v0, v1).
bool velocities_fit(const MotionState& from, const MotionState& to, double vmax, double alpha) {
  const double c = std::cos(alpha), s = std::sin(alpha), tol = 1e-12 * (1.0 + vmax);
  for (const Vec2& v : {from.vel, to.vel}) {
    if (std::abs(v.x()) > vmax * c + tol || std::abs(v.y()) > vmax * s + tol) return false;
  }
  return true;
}

struct Choice {
  double alpha = 0.0;
  double T = kInf;
};

// Scan alpha over [0, pi/2] (ends included) and refine the best by golden section.
Choice fastest_split(const MotionState& from, const MotionState& to, double vmax, double amax, bool require_fit) {
  constexpr int kScan = 48;
  Choice best;
  auto eval = [&](double alpha) {
    if (require_fit && !velocities_fit(from, to, vmax, alpha)) return kInf;
    return common_time(split_for(from, to, vmax, amax, alpha));
  };
  int best_i = -1;
  for (int i = 0; i <= kScan; ++i) {
    const double alpha = kHalfPi * i / kScan;
    const double T = eval(alpha);
    if (T < best.T) {
      best = {alpha, T};
      best_i = i;
    }
  }
  if (best_i < 0) return best;
  double lo = kHalfPi * std::max(0, best_i - 1) / kScan, hi = kHalfPi * std::min(kScan, best_i + 1) / kScan;
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
  double fa = eval(a), fb = eval(b);
  for (int i = 0; i < 40 && hi - lo > 1e-9; ++i) {
    if (fa < fb) {
      hi = b, b = a, fb = fa, a = hi - g * (hi - lo), fa = eval(a);
    } else {
      lo = a, a = b, fa = fb, b = lo + g * (hi - lo), fb = eval(b);
    }
  }
  for (const auto& [alpha, T] : {std::pair{a, fa}, std::pair{b, fb}}) {
    if (T < best.T) best = {alpha, T};
  }
  return best;
}

// A split on which both axes arrive exactly at T, the nearest to `prefer`.
std::optional<double> split_at_time(const MotionState& from, const MotionState& to, double vmax, double amax,
                                    double T, double prefer, bool require_fit) {
  constexpr int kScan = 256;
  std::optional<double> found;
  double best_gap = kInf;
  for (int i = 0; i <= kScan; ++i) {
    const double alpha = kHalfPi * i / kScan;
    if (require_fit && !velocities_fit(from, to, vmax, alpha)) continue;
    const Split s = split_for(from, to, vmax, amax, alpha);
    if (!s.x.feasible(T) || !s.y.feasible(T)) continue;
    if (std::abs(alpha - prefer) < best_gap) {
      best_gap = std::abs(alpha - prefer);
      found = alpha;
    }
  }
  if (!found && (!require_fit || velocities_fit(from, to, vmax, prefer))) {
    const Split s = split_for(from, to, vmax, amax, prefer);
    if (s.x.feasible(T) && s.y.feasible(T)) found = prefer;
  }
  return found;
}

std::string seconds(double t) {
  std::ostringstream o;
  o.precision(6);
  o << t << " s";
  return o.str();
}

// Check the planned profiles against the norm bounds at every piece boundary and on a fine
// grid: the last word on `feasible`.
bool within_limits(const Trajectory& tr, double vmax, double amax, double& worst_v, double& worst_a) {
  worst_v = worst_a = 0.0;
  const int n = std::max(200, static_cast<int>(tr.duration / 1e-3));
  for (int k = 0; k <= n; ++k) {
    const double t = tr.duration * k / n;
    double x, vx, ax, y, vy, ay;
    tr.x.evaluate(t, x, vx, ax);
    tr.y.evaluate(t, y, vy, ay);
    worst_v = std::max(worst_v, std::hypot(vx, vy));
    if (k < n) worst_a = std::max(worst_a, std::hypot(ax, ay));
  }
  return worst_v <= vmax * (1.0 + 1e-9) + 1e-12 && worst_a <= amax * (1.0 + 1e-9) + 1e-12;
}

}  // namespace

MotionState Trajectory::at(double t) const {
  MotionState s;
  double a;
  double px, py, vx, vy;
  x.evaluate(t, px, vx, a);
  y.evaluate(t, py, vy, a);
  s.pos = {px, py};
  s.vel = {vx, vy};
  theta.evaluate(t, s.theta, s.omega, a);
  return s;
}

std::vector<TrajectorySample> Trajectory::samples(double dt) const {
  std::vector<TrajectorySample> out;
  const auto n = static_cast<long>(std::floor(duration / dt + 1e-9));
  for (long k = 0; k <= n; ++k) {
    const double t = std::min(duration, static_cast<double>(k) * dt);
    out.push_back({t, at(t)});
  }
  if (out.empty() || out.back().t < duration - 1e-12) out.push_back({duration, at(duration)});
  return out;
}

Trajectory plan_trajectory(const TrajectoryRequest& rq) {
  Trajectory tr;
  MotionState to = rq.to;
  std::string reason;
  if (to.vel.norm() > rq.vmax) {
    reason = "target speed exceeds vmax; planned towards the target velocity clipped to vmax";
    to.vel *= rq.vmax / to.vel.norm();
  }
  if (rq.from.vel.norm() > rq.vmax * (1.0 + 1e-12)) {
    if (!reason.empty()) reason += "; ";
    reason += "start speed exceeds vmax; each axis brakes first";
  }
  const bool fit_possible = rq.from.vel.norm() <= rq.vmax * (1.0 + 1e-12);
  // Prefer splits whose speed box holds both end velocities; without one the norm bound may
  // break, which the final check reports.
  Choice fast = fastest_split(rq.from, to, rq.vmax, rq.amax, fit_possible);
  bool fitted = fit_possible && std::isfinite(fast.T);
  if (!std::isfinite(fast.T)) fast = fastest_split(rq.from, to, rq.vmax, rq.amax, false);
  if (!std::isfinite(fast.T)) {
    tr.reason = "no trajectory found within the limits";
    tr.x = {rq.from.pos.x(), rq.from.vel.x(), {}};
    tr.y = {rq.from.pos.y(), rq.from.vel.y(), {}};
    tr.theta = {rq.from.theta, rq.from.omega, {}};
    return tr;
  }

  // Rotation: its own limits, synchronised to the common time.
  const double theta_goal = rq.from.theta + wrap_angle(rq.to.theta - rq.from.theta);
  const Axis rot{rq.from.theta, rq.from.omega, theta_goal, rq.to.omega, {rq.omega_max, rq.alpha_max}};
  double T = fast.T;
  double alpha = fast.alpha;
  bool on_time = true;
  if (rq.time) {
    T = *rq.time;
    auto a = split_at_time(rq.from, to, rq.vmax, rq.amax, T, fast.alpha, fitted);
    if (!a && fitted) a = split_at_time(rq.from, to, rq.vmax, rq.amax, T, fast.alpha, false);
    if (a && (!rq.plan_rotation || rot.feasible(T))) {
      alpha = *a;
    } else {
      on_time = false;
      if (!reason.empty()) reason += "; ";
      if (T < fast.T) {
        reason += "time " + seconds(T) + " too short: the fastest arrival takes " + seconds(fast.T);
      } else if (a) {
        reason += "the rotation cannot arrive exactly at " + seconds(T);
      } else {
        reason += "no profile within the limits arrives exactly at " + seconds(T);
      }
      T = fast.T;
    }
  }
  if (rq.plan_rotation && !rq.time) {
    // The later of translation and rotation sets the time; look for a time both can meet.
    for (int i = 0; i < 16; ++i) {
      const double tr_rot = next_feasible(rot, std::max(T, rot.min_time()));
      if (!std::isfinite(tr_rot)) break;
      const auto a = split_at_time(rq.from, to, rq.vmax, rq.amax, tr_rot, alpha, fitted);
      if (a) {
        T = tr_rot;
        alpha = *a;
        break;
      }
      T = tr_rot + 1e-3 * (1.0 + tr_rot);
    }
  }
  const Split s = split_for(rq.from, to, rq.vmax, rq.amax, alpha);
  auto px = s.x.plan(T), py = s.y.plan(T);
  if (!px || !py) {
    tr.reason = "internal: the chosen split did not plan";
    return tr;
  }
  tr.x = *px;
  tr.y = *py;
  tr.duration = T;
  if (rq.plan_rotation) {
    auto pr = rot.plan(T);
    if (pr) {
      tr.theta = *pr;
    } else {
      tr.theta = {rq.from.theta, rq.from.omega, {}};
      if (!reason.empty()) reason += "; ";
      reason += "the rotation cannot be synchronised to " + seconds(T);
      on_time = false;
    }
  } else {
    tr.theta = {rq.from.theta, 0.0, {{T, 0.0}}};
  }
  double worst_v, worst_a;
  const bool limits_ok = within_limits(tr, rq.vmax, rq.amax, worst_v, worst_a);
  if (!limits_ok) {
    if (!reason.empty()) reason += "; ";
    std::ostringstream o;
    o << "the speed split cannot hold both end velocities: peak speed " << worst_v << " m/s, acceleration "
      << worst_a << " m/s^2";
    reason += o.str();
  }
  tr.feasible = reason.empty() && on_time && limits_ok;
  tr.reason = reason;
  return tr;
}

}  // namespace mslsim::strategy
