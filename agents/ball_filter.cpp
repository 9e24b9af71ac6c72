#include "agents/ball_filter.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

namespace mslsim::agents {

BallMotionEstimate roll_ball(const BallMotionEstimate& b, double bdf, double dt) {
  const double speed = b.vel.norm();
  if (speed <= 0.0 || dt <= 0.0) return b;
  // (3.4): time to stop; (3.5) distance; (3.6) speed. bdf < 0.
  const double t_stop = -speed / bdf;
  const double t = std::min(dt, t_stop);
  const double dist = speed * t + 0.5 * bdf * t * t;
  const double v = std::max(0.0, speed + bdf * t);
  const V2 dir = b.vel / speed;
  return {b.pos + dir * dist, dir * v};
}

BallFilter::BallFilter(const WorldModelParams& params, double bdf) : params_(params), bdf_(bdf) {}

void BallFilter::propagate(double dt) {
  if (dt <= 0.0) return;
  const BallMotionEstimate next = roll_ball({x_.head<2>(), x_.tail<2>()}, bdf_, dt);
  x_.head<2>() = next.pos;
  x_.tail<2>() = next.vel;
  Eigen::Matrix4d f = Eigen::Matrix4d::Identity();
  f(0, 2) = dt;
  f(1, 3) = dt;
  const double q = params_.ball_accel_sigma * params_.ball_accel_sigma;
  Eigen::Matrix4d qm = Eigen::Matrix4d::Zero();
  const double dt2 = dt * dt;
  for (int i = 0; i < 2; ++i) {
    qm(i, i) = q * dt2 * dt2 / 4.0;
    qm(i, i + 2) = qm(i + 2, i) = q * dt2 * dt / 2.0;
    qm(i + 2, i + 2) = q * dt2;
  }
  p_ = f * p_ * f.transpose() + qm;
}

bool BallFilter::update(double t, const V2& z, double sigma) {
  const double r = sigma * sigma;
  const double v0 = params_.ball_init_speed_sigma * params_.ball_init_speed_sigma;
  auto init = [&] {
    x_ << z.x(), z.y(), 0.0, 0.0;
    p_.setZero();
    p_(0, 0) = p_(1, 1) = r;
    p_(2, 2) = p_(3, 3) = v0;
    t_ = t;
    initialised_ = true;
    updates_since_reset_ = 0;
  };
  if (t < t_) return false;                                   // out-of-order frame: ignore
  if (!initialised_ || t - t_ > params_.ball_lost_timeout) {  // a new track
    const bool was = initialised_;
    init();
    return was;
  }
  propagate(t - t_);
  t_ = t;
  const Eigen::Matrix2d s = p_.topLeftCorner<2, 2>() + Eigen::Matrix2d::Identity() * r;
  const V2 innovation = z - x_.head<2>();
  const double mahalanobis2 = innovation.dot(s.ldlt().solve(innovation));
  const double gate = params_.ball_gate_sigmas;
  // The gate only acts once the filter has settled (a new track's velocity is still unknown).
  if (updates_since_reset_ >= 2 && mahalanobis2 > gate * gate) {
    // A kick or a bounce: keep the newest position, forget the velocity.
    init();
    return true;
  }
  Eigen::Matrix<double, 4, 2> k = p_.leftCols<2>() * s.inverse();
  x_ += k * innovation;
  p_ = (Eigen::Matrix4d::Identity() - k * Eigen::Matrix<double, 2, 4>::Identity()) * p_;
  ++updates_since_reset_;
  return false;
}

void BallFilter::hold(double t, const V2& pos, const V2& vel) {
  x_ << pos.x(), pos.y(), vel.x(), vel.y();
  const double r = params_.ball_sigma_c * params_.ball_sigma_c;
  p_.setZero();
  p_(0, 0) = p_(1, 1) = r;
  p_(2, 2) = p_(3, 3) = r;
  t_ = t;
  initialised_ = true;
  updates_since_reset_ = 2;
}

void BallFilter::kicked(double since) {
  if (!initialised_) return;
  const double v0 = params_.ball_init_speed_sigma * params_.ball_init_speed_sigma;
  const double moved = params_.ball_init_speed_sigma * std::max(0.0, since);
  p_.topRightCorner<2, 2>().setZero();
  p_.bottomLeftCorner<2, 2>().setZero();
  p_(0, 0) += moved * moved;
  p_(1, 1) += moved * moved;
  p_(2, 2) = p_(3, 3) = v0;
  updates_since_reset_ = 0;
}

BallMotionEstimate BallFilter::predict(double t) const {
  return roll_ball({x_.head<2>(), x_.tail<2>()}, bdf_, t - t_);
}

double BallFilter::position_sigma() const { return std::sqrt(0.5 * (p_(0, 0) + p_(1, 1))); }
double BallFilter::velocity_sigma() const { return std::sqrt(0.5 * (p_(2, 2) + p_(3, 3))); }

}  // namespace mslsim::agents
