// The worldmodel's ball filter: a Kalman filter over (position, velocity) whose prediction
// rolls the ball with the believed deceleration (thesis §3.3.2.2, (3.4)-(3.6)), with an
// innovation gate that treats a jump as a kick or a bounce and re-learns the velocity.
#pragma once

#include <Eigen/Core>

#include "agents/params.h"
#include "agents/team_frame.h"

namespace mslsim::agents {

struct BallMotionEstimate {
  V2 pos = V2::Zero();
  V2 vel = V2::Zero();
};

// Constant-deceleration rolling (3.4)-(3.6): the ball slows along its direction and stops.
BallMotionEstimate roll_ball(const BallMotionEstimate& b, double bdf, double dt);

class BallFilter {
 public:
  BallFilter() = default;
  BallFilter(const WorldModelParams& params, double bdf);

  void set_bdf(double bdf) { bdf_ = bdf; }
  double bdf() const { return bdf_; }

  // A position measurement at time t with standard deviation sigma. Returns true when the
  // innovation exceeded the gate (a kick, a bounce, a wrong track): the filter re-initialised.
  bool update(double t, const V2& z, double sigma);
  // Known state (the ball in one's own handler): position and velocity are taken as exact.
  void hold(double t, const V2& pos, const V2& vel);
  void reset() { initialised_ = false; }
  // The team knows the ball was kicked `since` seconds ago: its velocity is unknown again and its
  // position as uncertain as a kick could have moved it (a standing ball seen from far has a
  // measurement sigma so wide that the gate would not see the kick for a long time).
  void kicked(double since);

  bool initialised() const { return initialised_; }
  double time() const { return t_; }
  // The mean predicted to time t (t >= time(): forward with the BDF).
  BallMotionEstimate predict(double t) const;
  double position_sigma() const;  // sqrt of the mean position variance, m
  double velocity_sigma() const;  // m/s

 private:
  void propagate(double dt);

  WorldModelParams params_{};
  double bdf_ = 0.0;
  bool initialised_ = false;
  int updates_since_reset_ = 0;
  double t_ = 0.0;
  Eigen::Vector4d x_ = Eigen::Vector4d::Zero();  // x, y, vx, vy
  Eigen::Matrix4d p_ = Eigen::Matrix4d::Identity();
};

}  // namespace mslsim::agents
