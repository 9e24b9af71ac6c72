// The omni-wheel base's limits (internal): a DriveCommand in the robot frame becomes a
// velocity set-point in the global frame within speed, acceleration/braking and rotation
// limits, and within the with-ball limits while the handler holds the ball (docs/design.md §3
// table).
#pragma once

#include "engine/engine.h"

namespace mslsim::engine {

struct DriveState {
  Vec2 v;              // global frame, m/s
  double omega = 0.0;  // rad/s
};

// The next set-point from the current motion after one step of dt. Speeding up is limited to
// max_accel (with ball: with_ball_accel) and any change of velocity to max_brake (with ball:
// with_ball_accel), so the speed never grows faster than max_accel; rotation to max_omega and
// max_alpha.
DriveState limit_drive(const DriveState& current, double theta, const DriveCommand& cmd,
                       const RobotParams& params, bool holding_ball, double dt);

// Whether a motion (global frame) is within the with-ball limits plus the release tolerance;
// `mouth_distance` converts the rotation into the ball's speed at the mouth.
bool within_ball_limits(const DriveState& motion, double theta, const RobotParams& params,
                        double mouth_distance);

}  // namespace mslsim::engine
