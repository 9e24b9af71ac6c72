// Cubic polynomial trajectories (4.1)-(4.8) and their feasibility checks (4.9)-(4.15),
// Algorithm 4.1 and an exact 2D check.
#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "strategy/strategy.h"

namespace mslsim::strategy {

double Cubic1D::q(double t) const { return a0 + t * (a1 + t * (a2 + t * a3)); }    // (4.1)
double Cubic1D::qd(double t) const { return a1 + t * (2.0 * a2 + 3.0 * a3 * t); }  // (4.2)
double Cubic1D::qdd(double t) const { return 2.0 * a2 + 6.0 * a3 * t; }            // (4.3)

Cubic1D cubic_1d(double t0, double q0, double qd0, double tf, double qf, double qdf) {
  // (4.4)-(4.8)
  Eigen::Matrix4d m;
  m << 1, t0, t0 * t0, t0 * t0 * t0, 0, 1, 2 * t0, 3 * t0 * t0, 1, tf, tf * tf, tf * tf * tf, 0, 1,
      2 * tf, 3 * tf * tf;
  const Eigen::Vector4d a = m.fullPivLu().solve(Eigen::Vector4d(q0, qd0, qf, qdf));
  return {a(0), a(1), a(2), a(3), t0, tf};
}

double cubic_max_speed(const Cubic1D& c) {
  // (4.9)-(4.11) as magnitudes: the ends, and the extremum (4.10) when it lies inside.
  double m = std::max(std::abs(c.qd(c.t0)), std::abs(c.qd(c.tf)));
  if (c.a3 != 0.0) {
    const double te = -c.a2 / (3.0 * c.a3);
    if (te > c.t0 && te < c.tf) m = std::max(m, std::abs(c.qd(te)));
  }
  return m;
}

double cubic_max_accel(const Cubic1D& c) {
  return std::max(std::abs(c.qdd(c.t0)), std::abs(c.qdd(c.tf)));  // (4.13)
}

bool cubic_2d_feasible_sampled(const Cubic1D& x, const Cubic1D& y, double vmax, double amax,
                               double time_step) {
  // Algorithm 4.1, (4.14), (4.15)
  const long n = static_cast<long>(std::floor((x.tf - x.t0) / time_step + 1e-9));
  for (long k = 0; k <= n; ++k) {
    const double t = x.t0 + static_cast<double>(k) * time_step;
    if (std::hypot(x.qd(t), y.qd(t)) > vmax) return false;
    if (std::hypot(x.qdd(t), y.qdd(t)) > amax) return false;
  }
  return true;
}

double cubic_2d_max_speed(const Cubic1D& x, const Cubic1D& y) {
  // |v|^2 is a quartic; its derivative g(t) = 2 (vx ax + vy ay) is a cubic whose roots are
  // bracketed between the roots of g' (a quadratic) and found by bisection.
  auto g = [&](double t) { return x.qd(t) * x.qdd(t) + y.qd(t) * y.qdd(t); };
  // g(t) = c3 t^3 + c2 t^2 + c1 t + c0 with vx = b0 + b1 t + b2 t^2, ax = b1 + 2 b2 t.
  auto coeffs = [](const Cubic1D& c, double out[4]) {
    const double b0 = c.a1, b1 = 2 * c.a2, b2 = 3 * c.a3;
    out[0] += b0 * b1;
    out[1] += b1 * b1 + 2 * b0 * b2;
    out[2] += 3 * b1 * b2;
    out[3] += 2 * b2 * b2;
  };
  double k[4] = {0, 0, 0, 0};
  coeffs(x, k);
  coeffs(y, k);
  std::vector<double> cuts{x.t0, x.tf};
  // g'(t) = 3 k3 t^2 + 2 k2 t + k1
  const double A = 3 * k[3], B = 2 * k[2], C = k[1];
  if (A != 0.0) {
    const double disc = B * B - 4 * A * C;
    if (disc >= 0.0) {
      for (double s : {-1.0, 1.0}) cuts.push_back((-B + s * std::sqrt(disc)) / (2 * A));
    }
  } else if (B != 0.0) {
    cuts.push_back(-C / B);
  }
  std::sort(cuts.begin(), cuts.end());
  auto speed = [&](double t) { return std::hypot(x.qd(t), y.qd(t)); };
  double best = std::max(speed(x.t0), speed(x.tf));
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    double lo = std::max(cuts[i], x.t0), hi = std::min(cuts[i + 1], x.tf);
    if (!(hi > lo)) continue;
    double glo = g(lo);
    const double ghi = g(hi);
    if ((glo > 0.0) == (ghi > 0.0)) continue;
    for (int it = 0; it < 100; ++it) {
      const double mid = 0.5 * (lo + hi), gm = g(mid);
      if ((gm > 0.0) == (glo > 0.0)) {
        lo = mid;
        glo = gm;
      } else {
        hi = mid;
      }
    }
    best = std::max(best, speed(0.5 * (lo + hi)));
  }
  return best;
}

bool cubic_2d_feasible_exact(const Cubic1D& x, const Cubic1D& y, double vmax, double amax) {
  // The acceleration is linear in t, so its norm is convex: maximal at an end.
  const double amax_seen =
      std::max(std::hypot(x.qdd(x.t0), y.qdd(x.t0)), std::hypot(x.qdd(x.tf), y.qdd(x.tf)));
  return cubic_2d_max_speed(x, y) <= vmax && amax_seen <= amax;
}

}  // namespace mslsim::strategy
