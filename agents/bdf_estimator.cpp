#include "agents/bdf_estimator.h"

#include <cmath>

#include <Eigen/Dense>

namespace mslsim::agents {

void BdfEstimator::add(double t, const V2& z, double filtered_speed) {
  if (filtered_speed < params_.bdf_estimate_min_speed) {
    interrupt();
    return;
  }
  if (n_ > 0 && t <= t_[n_ - 1]) return;
  if (n_ == kCapacity) close_segment();
  t_[n_] = t;
  x_[n_] = z.x();
  y_[n_] = z.y();
  ++n_;
}

void BdfEstimator::interrupt() { close_segment(); }

void BdfEstimator::close_segment() {
  const int n = n_;
  n_ = 0;
  if (n < 8) return;
  const double duration = t_[n - 1] - t_[0];
  if (duration < params_.bdf_estimate_window) return;
  // Least squares on a centred time base: columns 1, tau, tau^2 / 2.
  const double t_mid = 0.5 * (t_[0] + t_[n - 1]);
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atx = Eigen::Vector3d::Zero(), aty = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) {
    const double tau = t_[i] - t_mid;
    const Eigen::Vector3d row(1.0, tau, 0.5 * tau * tau);
    ata += row * row.transpose();
    atx += row * x_[i];
    aty += row * y_[i];
  }
  const auto ldlt = ata.ldlt();
  const Eigen::Vector3d cx = ldlt.solve(atx), cy = ldlt.solve(aty);
  const V2 v_mid(cx(1), cy(1)), a(cx(2), cy(2));
  const double speed = v_mid.norm();
  if (speed <= 0.0) return;
  const double bdf = a.dot(v_mid) / speed;
  // The ball must have rolled through the whole segment: no stop inside it.
  if (speed + bdf * 0.5 * duration <= 0.0) return;
  const double w = n * duration * duration * duration * duration;
  weighted_sum_ += w * bdf;
  weight_ += w;
  ++segments_;
}

std::optional<double> BdfEstimator::estimate() const {
  if (weight_ <= 0.0) return std::nullopt;
  const double bdf = weighted_sum_ / weight_;
  if (!(bdf < 0.0)) return std::nullopt;  // a BDF is a deceleration (3.4)
  return bdf;
}

}  // namespace mslsim::agents
