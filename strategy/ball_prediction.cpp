// Ball prediction library of Listing 3.1 (§3.3.2.2): (3.4)-(3.6) with the thesis' average BDF,
// and the slide-then-roll belief of its reference [7] as two such phases.
#include <algorithm>
#include <cmath>

#include "strategy/strategy.h"

namespace mslsim::strategy {
namespace {

// Constant-deceleration phases along the ball's direction: (deceleration < 0, duration).
struct Phase {
  double decel;
  double duration;
};
struct Phases {
  Phase p[2];
  int n = 0;
};

Phases phases_of(const BallMotion& ball, const BallBelief& b) {
  Phases out;
  const double v = ball.vel.norm();
  if (b.model == BallModel::SlideThenRoll && v > ball.roll_speed && b.slide_decel < 0.0) {
    const double v_roll = std::max(ball.roll_speed, 0.0);
    out.p[out.n++] = {b.slide_decel, (v - v_roll) / -b.slide_decel};
    out.p[out.n++] = {b.bdf, v_roll / -b.bdf};
  } else {
    out.p[out.n++] = {b.bdf, v / -b.bdf};  // (3.4)
  }
  return out;
}

}  // namespace

BallMotion predict_ball(const BallMotion& ball, double dt, const BallBelief& belief) {
  BallMotion out = ball;
  double v = ball.vel.norm();
  if (!(v > 0.0) || !(dt > 0.0)) return out;
  const Vec2 dir = ball.vel / v;
  const Phases ph = phases_of(ball, belief);
  double left = dt, dist = 0.0;
  for (int k = 0; k < ph.n && left > 0.0; ++k) {
    const double t = std::min(left, ph.p[k].duration);  // substitute t_stop for dt (3.4)
    dist += v * t + 0.5 * ph.p[k].decel * t * t;        // (3.5)
    v = std::max(0.0, v + ph.p[k].decel * t);           // (3.6)
    left -= t;
    if (k == 0 && ph.n == 2 && left > 0.0) out.roll_speed = 0.0;  // now rolling
  }
  out.pos = ball.pos + dir * dist;
  out.vel = dir * v;
  return out;
}

double ball_stop_time(const BallMotion& ball, const BallBelief& belief) {
  const Phases ph = phases_of(ball, belief);
  double t = 0.0;
  for (int k = 0; k < ph.n; ++k) t += ph.p[k].duration;
  return t;
}

double ball_stop_distance(const BallMotion& ball, const BallBelief& belief) {
  return (predict_ball(ball, ball_stop_time(ball, belief), belief).pos - ball.pos).norm();
}

BallTravel ball_time_to_distance(const BallMotion& ball, double dist, const BallBelief& belief) {
  BallTravel out;
  double v = ball.vel.norm();
  if (dist <= 0.0) {
    out.reached = true;
    return out;
  }
  const Phases ph = phases_of(ball, belief);
  double t = 0.0, covered = 0.0;
  for (int k = 0; k < ph.n; ++k) {
    const double a = ph.p[k].decel, T = ph.p[k].duration;
    const double d_phase = v * T + 0.5 * a * T * T;
    if (covered + d_phase >= dist) {
      // Solve (3.5) for the time: 0.5 a t^2 + v t - s = 0, the earlier root, written without
      // cancellation.
      const double s = dist - covered;
      const double disc = std::max(0.0, v * v + 2.0 * a * s);
      out.time = t + 2.0 * s / (v + std::sqrt(disc));
      out.dist_reached = dist;
      out.reached = true;
      return out;
    }
    covered += d_phase;
    t += T;
    v = std::max(0.0, v + a * T);
  }
  out.time = t;
  out.dist_reached = covered;
  out.reached = false;
  return out;
}

Segment ball_trajectory(const BallMotion& ball, double length) {
  const double v = ball.vel.norm();
  if (!(v > 0.0)) return {ball.pos, ball.pos};
  return {ball.pos, ball.pos + ball.vel / v * length};
}

namespace {

// predict_ball's position along one ball's path with the speed, direction and phases worked out
// once: the same operations in the same order as predict_ball, so the same positions.
struct BallPath {
  BallPath(const BallMotion& b, const BallBelief& belief) : ball(b) {
    v0 = ball.vel.norm();
    moving = v0 > 0.0;
    if (!moving) return;
    dir = ball.vel / v0;
    ph = phases_of(ball, belief);
  }
  Vec2 pos(double dt) const {
    if (!moving || !(dt > 0.0)) return ball.pos;
    double v = v0, left = dt, dist = 0.0;
    for (int k = 0; k < ph.n && left > 0.0; ++k) {
      const double t = std::min(left, ph.p[k].duration);
      dist += v * t + 0.5 * ph.p[k].decel * t * t;
      v = std::max(0.0, v + ph.p[k].decel * t);
      left -= t;
    }
    return ball.pos + dir * dist;
  }
  // No phase speeds the ball up: it never moves faster than it does now.
  bool never_faster() const {
    for (int k = 0; k < ph.n; ++k)
      if (!(ph.p[k].decel < 0.0)) return false;
    return true;
  }
  const BallMotion& ball;
  double v0 = 0.0;
  bool moving = false;
  Vec2 dir = Vec2::Zero();
  Phases ph;
};

// A gap known to exceed this by the rate bound is positive whatever the rounding of the
// computed one (metres; rounding is some 1e-14 m on a field).
constexpr double kGapBoundMargin = 1e-9;
// Relative margin within which the sign of |d| - reach is left to the square root; outside it
// the squared comparison cannot disagree (rounding errors are ~1e-16 relative).
constexpr double kSignMargin = 1e-9;

// How fast the gap between the ball and the robot's reach can close at most (m/s): the ball's
// speed (it only slows down), the robot's drift and its reach's growth (at most vmax).
double gap_closing_bound(double ball_speed, const RobotReach& robot) {
  return ball_speed + robot.vel.norm() + std::max(0.0, robot.vmax);
}

}  // namespace

BallIntercept ball_intercept(const BallMotion& ball, const BallBelief& belief,
                             const RobotReach& robot, double horizon, double step) {
  const BallPath path(ball, belief);
  const double tv = robot.amax > 0.0 ? robot.vmax / robot.amax : 0.0;
  auto gap = [&](double t) {
    const double grow =
        t <= tv ? 0.5 * robot.amax * t * t : 0.5 * robot.amax * tv * tv + robot.vmax * (t - tv);
    const Vec2 centre = robot.pos + robot.vel * t;
    return (path.pos(t) - centre).norm() - (robot.reach_radius + grow);
  };
  // gap(t) <= 0, as gap evaluates it: the squared comparison decides unless the distance is
  // within a relative kSignMargin of the reach (then the square root does, as in gap).
  auto closed = [&](double t) {
    const double grow =
        t <= tv ? 0.5 * robot.amax * t * t : 0.5 * robot.amax * tv * tv + robot.vmax * (t - tv);
    const Vec2 centre = robot.pos + robot.vel * t;
    const Vec2 d = path.pos(t) - centre;
    const double reach = robot.reach_radius + grow;
    const double d2 = d.squaredNorm();
    if (reach > 0.0 && std::isfinite(d2) && std::isfinite(reach)) {
      const double hi = reach * (1.0 + kSignMargin), lo = reach * (1.0 - kSignMargin);
      if (d2 > hi * hi) return false;
      if (d2 < lo * lo) return true;
    }
    return d.norm() - reach <= 0.0;
  };
  BallIntercept out;
  if (!(step > 0.0)) return out;
  // The gap closes no faster than the ball, the robot's drift and its reach grow together: a
  // sample it cannot have closed by is skipped without changing which sample first closes it.
  const bool bounded = path.never_faster();
  const double rate = gap_closing_bound(path.moving ? path.v0 : 0.0, robot);
  double prev = 0.0;
  const double g0 = gap(0.0);
  if (g0 <= 0.0) {
    out.found = true;
  } else {
    double t_known = 0.0, g_known = g0;  // the last evaluated sample and its gap
    for (double t = step; t <= horizon + 1e-12; t += step) {
      if (bounded && (t - t_known) * rate < g_known - kGapBoundMargin) {
        prev = t;
        continue;
      }
      const double g = gap(t);
      if (g <= 0.0) {
        double lo = prev, hi = t;
        for (int i = 0; i < 60; ++i) {
          const double mid = 0.5 * (lo + hi);
          if (mid == lo || mid == hi) break;  // lo and hi adjacent: no further step moves them
          (closed(mid) ? hi : lo) = mid;
        }
        out.found = true;
        out.t = hi;
        break;
      }
      t_known = t;
      g_known = g;
      prev = t;
    }
  }
  if (out.found) {
    out.ball = predict_ball(ball, out.t, belief);
    out.point = out.ball.pos;
  }
  return out;
}

}  // namespace mslsim::strategy
