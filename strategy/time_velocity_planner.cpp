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
#include <tuple>
#include <utility>

#include "strategy/strategy.h"

namespace mslsim::strategy {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kHalfPi = std::numbers::pi / 2.0;
constexpr double kSpeedSlack = 1e-9;  // relative, see plan_trajectory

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

Split split_for(const MotionState& from, const MotionState& to, double vmax, double amax,
                double alpha) {
  const double c = alpha >= kHalfPi ? 0.0 : std::cos(alpha),
               s = alpha <= 0.0 ? 0.0 : std::sin(alpha);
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
  const double tx = s.x.min_time(), ty = s.y.min_time();
  // The slower axis can arrive at its own minimum time; only the faster one needs checking.
  if (tx >= ty ? s.y.feasible(tx) : s.x.feasible(ty)) return std::max(tx, ty);
  double T = std::max(tx, ty);
  for (int i = 0; i < 8 && std::isfinite(T); ++i) {
    const double nx = next_feasible(s.x, T);
    const double ny = next_feasible(s.y, nx);
    if (ny == nx) return nx;
    T = ny;
  }
  return kInf;
}

// The splits whose speed box holds both end velocities: [lo, hi] (empty when lo > hi).
std::pair<double, double> fit_range(const MotionState& from, const MotionState& to, double vmax) {
  const double mx = std::max(std::abs(from.vel.x()), std::abs(to.vel.x())) / vmax;
  const double my = std::max(std::abs(from.vel.y()), std::abs(to.vel.y())) / vmax;
  return {std::asin(std::min(1.0, my)), std::acos(std::min(1.0, mx))};
}

struct Choice {
  double alpha = 0.0;
  double T = kInf;
};

// Scan alpha over the allowed splits (ends included) and refine the best by golden section.
Choice fastest_split(const MotionState& from, const MotionState& to, double vmax, double amax,
                     bool require_fit) {
  constexpr int kScan = 24;
  Choice best;
  double lo0 = 0.0, hi0 = kHalfPi;
  if (require_fit) {
    std::tie(lo0, hi0) = fit_range(from, to, vmax);
    if (lo0 > hi0 + 1e-12) return best;
    hi0 = std::max(lo0, hi0);
  }
  auto eval = [&](double alpha) {
    return common_time(split_for(from, to, vmax, amax, std::clamp(alpha, lo0, hi0)));
  };
  int best_i = -1;
  for (int i = 0; i <= kScan; ++i) {
    const double alpha = lo0 + (hi0 - lo0) * i / kScan;
    const double T = eval(alpha);
    if (T < best.T) {
      best = {alpha, T};
      best_i = i;
    }
  }
  if (best_i < 0) return best;
  double lo = lo0 + (hi0 - lo0) * std::max(0, best_i - 1) / kScan,
         hi = lo0 + (hi0 - lo0) * std::min(kScan, best_i + 1) / kScan;
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
  double fa = eval(a), fb = eval(b);
  for (int i = 0; i < 40 && hi - lo > 1e-7; ++i) {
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

// A split on which both axes arrive exactly at T, the nearest to `prefer` (tried first: for
// T at or after the fastest time it usually works).
std::optional<double> split_at_time(const MotionState& from, const MotionState& to, double vmax,
                                    double amax, double T, double prefer, bool require_fit) {
  double lo = 0.0, hi = kHalfPi;
  if (require_fit) {
    std::tie(lo, hi) = fit_range(from, to, vmax);
    if (lo > hi + 1e-12) return std::nullopt;
    hi = std::max(lo, hi);
  }
  auto works = [&](double alpha) {
    const Split s = split_for(from, to, vmax, amax, alpha);
    return s.x.feasible(T) && s.y.feasible(T);
  };
  prefer = std::clamp(prefer, lo, hi);
  if (works(prefer)) return prefer;
  constexpr int kScan = 256;
  for (int step = 1; step <= kScan; ++step) {  // outwards from `prefer`
    for (double sign : {-1.0, 1.0}) {
      const double alpha = prefer + sign * (hi - lo) * step / kScan;
      if (alpha < lo || alpha > hi) continue;
      if (works(alpha)) return alpha;
    }
  }
  return std::nullopt;
}

std::string seconds(double t) {
  std::ostringstream o;
  o.precision(6);
  o << t << " s";
  return o.str();
}

// Check the planned profiles against the norm bounds, exactly: on every interval between the
// two axes' piece boundaries the velocity is affine (its norm convex, so largest at an end)
// and the acceleration constant. The last word on `feasible`.
bool within_limits(const Trajectory& tr, double vmax, double amax, double& worst_v,
                   double& worst_a) {
  worst_v = worst_a = 0.0;
  std::vector<double> cuts{0.0, tr.duration};
  for (const Profile1D* p : {&tr.x, &tr.y}) {
    double t = 0.0;
    for (const auto& piece : p->pieces) cuts.push_back(t += piece.duration);
  }
  std::sort(cuts.begin(), cuts.end());
  double x, vx, ax, y, vy, ay;
  for (std::size_t k = 0; k < cuts.size(); ++k) {
    const double t = std::min(cuts[k], tr.duration);
    tr.x.evaluate(t, x, vx, ax);
    tr.y.evaluate(t, y, vy, ay);
    worst_v = std::max(worst_v, std::hypot(vx, vy));
    if (k + 1 < cuts.size() && cuts[k + 1] - t > 0.0) {
      tr.x.evaluate(0.5 * (t + std::min(cuts[k + 1], tr.duration)), x, vx, ax);
      tr.y.evaluate(0.5 * (t + std::min(cuts[k + 1], tr.duration)), y, vy, ay);
      worst_a = std::max(worst_a, std::hypot(ax, ay));
    }
  }
  return worst_v <= vmax * (1.0 + 1e-9) + 1e-12 && worst_a <= amax * (1.0 + 1e-9) + 1e-12;
}

// Whether one speed box (cos a, sin a) * vmax holds both velocities.
bool has_fit(const Vec2& v0, const Vec2& v1, double vmax) {
  const double mx = std::max(std::abs(v0.x()), std::abs(v1.x())) / vmax;
  const double my = std::max(std::abs(v0.y()), std::abs(v1.y())) / vmax;
  return mx * mx + my * my <= 1.0;
}

Profile1D prepend(double x0, double v0, double accel, double duration, const Profile1D& rest) {
  Profile1D p;
  p.x0 = x0;
  p.v0 = v0;
  if (duration > 0.0) p.pieces.push_back({duration, accel});
  p.pieces.insert(p.pieces.end(), rest.pieces.begin(), rest.pieces.end());
  return p;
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

namespace {

// The planner proper: one speed/acceleration split for the whole trajectory.
Trajectory plan_split(const TrajectoryRequest& rq) {
  Trajectory tr;
  MotionState to = rq.to;
  std::string reason;
  if (to.vel.norm() > rq.vmax) {
    if (to.vel.norm() > rq.vmax * (1.0 + kSpeedSlack)) {
      reason = "target speed exceeds vmax; planned towards the target velocity clipped to vmax";
    }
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
  const Axis rot{
      rq.from.theta, rq.from.omega, theta_goal, rq.to.omega, {rq.omega_max, rq.alpha_max}};
  double T = fast.T;
  double alpha = fast.alpha;
  bool on_time = true;
  if (rq.time) {
    T = *rq.time;
    auto a = split_at_time(rq.from, to, rq.vmax, rq.amax, T, fast.alpha, fitted);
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
    o << "the speed split cannot hold both end velocities: peak speed " << worst_v
      << " m/s, acceleration " << worst_a << " m/s^2";
    reason += o.str();
  }
  tr.feasible = reason.empty() && on_time && limits_ok;
  tr.reason = reason;
  return tr;
}

}  // namespace

}  // namespace mslsim::strategy

namespace mslsim::strategy {

namespace {

// A straight start and end around the split: brake along v0 from |v0| to lambda |v0| and, at the
// end, accelerate along v1 from mu |v1| to |v1|, both at amax (|a| = amax, |v| monotone), so
// that the split plans between slower velocities that one speed box can hold with room for
// the other axis. `rq` carries the planning vmax.
Trajectory compose(const TrajectoryRequest& rq, double lambda, double mu) {
  const double a = rq.amax;
  const double v0n = rq.from.vel.norm(), v1n = rq.to.vel.norm();
  const Vec2 u0 = v0n > 0.0 ? Vec2(rq.from.vel / v0n) : Vec2(Vec2::Zero());
  const Vec2 u1 = v1n > 0.0 ? Vec2(rq.to.vel / v1n) : Vec2(Vec2::Zero());
  const double tb = (1.0 - lambda) * v0n / a, te = (1.0 - mu) * v1n / a;
  TrajectoryRequest mid = rq;
  mid.plan_rotation = false;
  mid.from.pos = rq.from.pos + u0 * (v0n * tb - 0.5 * a * tb * tb);
  mid.from.vel = rq.from.vel * lambda;
  mid.to.pos = rq.to.pos - u1 * (mu * v1n * te + 0.5 * a * te * te);
  mid.to.vel = rq.to.vel * mu;
  Trajectory tr;
  if (rq.time) {
    if (*rq.time < tb + te) {
      tr.reason = "too short for the straight start and end";
      return tr;
    }
    mid.time = *rq.time - tb - te;
  }
  const Trajectory m = plan_split(mid);
  tr = m;
  tr.duration = tb + m.duration + te;
  tr.x = prepend(rq.from.pos.x(), rq.from.vel.x(), -a * u0.x(), tb, m.x);
  tr.y = prepend(rq.from.pos.y(), rq.from.vel.y(), -a * u0.y(), tb, m.y);
  if (te > 0.0) {
    tr.x.pieces.push_back({te, a * u1.x()});
    tr.y.pieces.push_back({te, a * u1.y()});
  }
  return tr;
}

void plan_rotation_over(const TrajectoryRequest& rq, Trajectory& tr) {
  if (!rq.plan_rotation) {
    tr.theta = {rq.from.theta, 0.0, {{tr.duration, 0.0}}};
    return;
  }
  const double goal = rq.from.theta + wrap_angle(rq.to.theta - rq.from.theta);
  auto rot = plan_at_time_1d(rq.from.theta, rq.from.omega, goal, rq.to.omega,
                             {rq.omega_max, rq.alpha_max}, tr.duration);
  if (rot) {
    tr.theta = *rot;
    return;
  }
  tr.theta = {rq.from.theta, rq.from.omega, {}};
  tr.feasible = false;
  tr.reason += std::string(tr.reason.empty() ? "" : "; ") +
               "the rotation cannot be synchronised to " + seconds(tr.duration);
}

// The straight start/end fractions to try, from the least to the most conservative.
std::vector<std::pair<double, double>> fallbacks(const TrajectoryRequest& rq) {
  const double v0n = rq.from.vel.norm(), v1n = rq.to.vel.norm();
  std::vector<std::pair<double, double>> out;
  if (v0n > 0.0) {  // the largest fraction of v0 that fits one box with v1
    double lo = 0.0, hi = 1.0;
    for (int i = 0; i < 60; ++i) {
      const double m = 0.5 * (lo + hi);
      (has_fit(m * rq.from.vel, rq.to.vel, rq.vmax) ? lo = m : hi = m);
    }
    if (lo > 0.0) out.emplace_back(lo, 1.0);
  }
  constexpr double kRoom = 0.7;  // end speeds at most this fraction of vmax leave room
  out.emplace_back(v0n > 0.0 ? std::min(1.0, kRoom * rq.vmax / v0n) : 1.0,
                   v1n > 0.0 ? std::min(1.0, kRoom * rq.vmax / v1n) : 1.0);
  out.emplace_back(0.0, 0.0);  // rest to rest in the middle: always possible
  return out;
}

// The fastest feasible plan: the split alone, unless it is slow (a narrow speed box) or
// infeasible, in which case the straight start/end variants compete.
Trajectory fastest_plan(const TrajectoryRequest& untimed) {
  Trajectory best = plan_split(untimed);
  // Neither axis can beat its own 1D optimum at the full bounds.
  const double lower =
      std::max(min_time_1d(untimed.from.pos.x(), untimed.from.vel.x(), untimed.to.pos.x(),
                           untimed.to.vel.x(), {untimed.vmax, untimed.amax}),
               min_time_1d(untimed.from.pos.y(), untimed.from.vel.y(), untimed.to.pos.y(),
                           untimed.to.vel.y(), {untimed.vmax, untimed.amax}));
  constexpr double kSlowFactor = 1.25;  // worth trying the alternatives beyond this
  if (best.feasible && best.duration <= kSlowFactor * lower + 0.05) return best;
  for (const auto& [lambda, mu] : fallbacks(untimed)) {
    Trajectory t = compose(untimed, lambda, mu);
    if (!t.feasible) continue;
    plan_rotation_over(untimed, t);
    if (t.feasible && (!best.feasible || t.duration < best.duration)) best = t;
  }
  return best;
}

Trajectory plan_within(const TrajectoryRequest& rq) {
  TrajectoryRequest untimed = rq;
  untimed.time.reset();
  if (!rq.time) return fastest_plan(untimed);
  Trajectory direct = plan_split(rq);
  if (direct.feasible) return direct;
  Trajectory fastest = fastest_plan(untimed);
  if (*rq.time < fastest.duration) {
    fastest.feasible = false;
    fastest.reason = "time " + seconds(*rq.time) + " too short: the fastest arrival takes " +
                     seconds(fastest.duration);
    return fastest;
  }
  for (const auto& [lambda, mu] : fallbacks(rq)) {
    Trajectory t = compose(rq, lambda, mu);
    if (!t.feasible) continue;
    plan_rotation_over(rq, t);
    if (t.feasible) return t;
  }
  fastest.feasible = false;
  fastest.reason = "no profile within the limits arrives exactly at " + seconds(*rq.time);
  return fastest;
}

}  // namespace

Trajectory plan_trajectory(const TrajectoryRequest& request) {
  // Velocities exactly at vmax must fit the speed boxes despite rounding: plan with a bound
  // larger by a relative 1e-9 (far below any physical meaning).
  TrajectoryRequest rq = request;
  rq.vmax *= 1.0 + kSpeedSlack;
  std::string notes;
  if (rq.to.vel.norm() > rq.vmax) {
    notes = "target speed exceeds vmax; planned towards the target velocity clipped to vmax";
    rq.to.vel *= rq.vmax / rq.to.vel.norm();
  }
  if (rq.from.vel.norm() > rq.vmax) {
    notes += std::string(notes.empty() ? "" : "; ") +
             "start speed exceeds vmax; the trajectory brakes first";
  }
  Trajectory tr = plan_within(rq);
  if (!notes.empty()) {
    tr.feasible = false;
    tr.reason = tr.reason.empty() ? notes : notes + "; " + tr.reason;
  }
  return tr;
}

}  // namespace mslsim::strategy
