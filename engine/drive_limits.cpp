#include "engine/drive_limits.h"

#include <algorithm>
#include <cmath>

#include "engine/vec2_math.h"

namespace mslsim::engine {

namespace {

Vec2 clamp_norm(Vec2 v, double max) {
  const double n = norm(v);
  return n > max ? (max / n) * v : v;
}

}  // namespace

DriveState limit_drive(const DriveState& current, double theta, const DriveCommand& cmd,
                       const RobotParams& p, bool holding_ball, double dt) {
  Vec2 local{cmd.vx, cmd.vy};
  double omega = cmd.omega;
  if (!std::isfinite(local.x) || !std::isfinite(local.y)) local = {};
  if (!std::isfinite(omega)) omega = 0.0;
  local = clamp_norm(local, p.max_speed);
  double max_omega = p.max_omega;
  double accel = p.max_accel;
  double brake = p.max_brake;
  if (holding_ball) {
    // Forward up to with_ball_forward; sideways and backwards up to with_ball_sideways.
    local.x = std::clamp(local.x, -p.with_ball_sideways, p.with_ball_forward);
    local.y = std::clamp(local.y, -p.with_ball_sideways, p.with_ball_sideways);
    max_omega = std::min(max_omega, p.with_ball_omega);
    accel = std::min(accel, p.with_ball_accel);
    brake = std::min(brake, p.with_ball_accel);
  }
  const Vec2 desired = rotate(local, theta);
  const Vec2 change = desired - current.v;
  const double limit = (norm(desired) > norm(current.v) ? accel : brake) * dt;
  DriveState next;
  next.v = current.v + clamp_norm(change, limit);
  // The current motion may exceed the limits after a collision: never speed up beyond them.
  if (norm(next.v) > p.max_speed && norm(next.v) > norm(current.v)) next.v = current.v;
  omega = std::clamp(omega, -max_omega, max_omega);
  next.omega =
      current.omega + std::clamp(omega - current.omega, -p.max_alpha * dt, p.max_alpha * dt);
  return next;
}

bool within_ball_limits(const DriveState& motion, double theta, const RobotParams& p,
                        double mouth_distance) {
  const Vec2 local = rotate(motion.v, -theta);
  const double tol = p.handler_hold_release_tolerance;
  return local.x <= p.with_ball_forward + tol && local.x >= -p.with_ball_sideways - tol &&
         std::abs(local.y) <= p.with_ball_sideways + tol &&
         std::abs(motion.omega) * mouth_distance <= p.with_ball_omega * mouth_distance + tol;
}

}  // namespace mslsim::engine
