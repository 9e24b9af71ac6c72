// The drive limits hold over random command sequences: speed <= 5 m/s, speeding up <= 2.5 m/s^2,
// any change of velocity <= 4 m/s^2, |omega| <= 6 rad/s, |alpha| <= 5 rad/s^2; and a command
// within the limits is reached.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "engine/drive_limits.h"
#include "engine/random_stream.h"
#include "engine_test_support.h"

namespace mslsim::engine::testing {
namespace {

TEST(DriveLimits, NeverExceededOverRandomCommandSequences) {
  const EngineParams p = quiet_params();
  const RobotParams& r = p.robot;
  const double eps = 2e-5;
  RandomStream rng(99);
  World w(p, 3);
  clear_robots(w);
  w.set_robot_active(Team::Home, 1, true);
  double max_speed_seen = 0.0;
  for (int seq = 0; seq < 150; ++seq) {
    w.place_robot(Team::Home, 1, {0.0, 0.0, 2.0 * kPi * rng.uniform()});
    for (int c = 0; c < 4; ++c) {
      DriveCommand cmd;
      cmd.vx = 14.0 * rng.uniform() - 7.0;
      cmd.vy = 14.0 * rng.uniform() - 7.0;
      cmd.omega = 20.0 * rng.uniform() - 10.0;
      w.command(Team::Home, 1, cmd);
      const int steps = static_cast<int>((0.1 + 0.2 * rng.uniform()) / p.dt);
      for (int k = 0; k < steps; ++k) {
        const RobotState before = w.robot(Team::Home, 1);
        w.step();
        const RobotState& after = w.robot(Team::Home, 1);
        const double s0 = std::hypot(before.vx, before.vy), s1 = std::hypot(after.vx, after.vy);
        const double dv = std::hypot(after.vx - before.vx, after.vy - before.vy);
        ASSERT_LE(s1, r.max_speed + eps);
        ASSERT_LE(s1 - s0, r.max_accel * p.dt + eps);
        ASSERT_LE(dv, r.max_brake * p.dt + eps);
        ASSERT_LE(std::abs(after.omega), r.max_omega + eps);
        ASSERT_LE(std::abs(after.omega - before.omega), r.max_alpha * p.dt + eps);
        max_speed_seen = std::max(max_speed_seen, s1);
      }
    }
  }
  EXPECT_GT(max_speed_seen, 1.5);  // the limits were actually exercised
}

TEST(DriveLimits, ACommandWithinTheLimitsIsReachedInTheRobotFrame) {
  const EngineParams p = quiet_params();
  World w(p, 3);
  clear_robots(w);
  add_robot(w, Team::Home, 1, {0.0, 0.0, kPi / 2});
  DriveCommand cmd;
  cmd.vx = 2.0;  // forward = +y at heading pi/2
  cmd.vy = 1.0;  // left = -x
  w.command(Team::Home, 1, cmd);
  // |v| = sqrt(5) at 2.5 m/s^2: reached after about 0.9 s.
  for (int k = 0; k < static_cast<int>(0.85 / p.dt); ++k) w.step();
  EXPECT_LT(std::hypot(w.robot(Team::Home, 1).vx, w.robot(Team::Home, 1).vy), std::sqrt(5.0));
  for (int k = 0; k < static_cast<int>(0.2 / p.dt); ++k) w.step();
  EXPECT_NEAR(w.robot(Team::Home, 1).vx, -1.0, 1e-4);
  EXPECT_NEAR(w.robot(Team::Home, 1).vy, 2.0, 1e-4);
  // Braking at 4 m/s^2: stopped after sqrt(5) / 4 = 0.56 s.
  w.command(Team::Home, 1, DriveCommand{});
  for (int k = 0; k < static_cast<int>(0.5 / p.dt); ++k) w.step();
  EXPECT_GT(std::hypot(w.robot(Team::Home, 1).vx, w.robot(Team::Home, 1).vy), 0.1);
  for (int k = 0; k < static_cast<int>(0.1 / p.dt); ++k) w.step();
  EXPECT_NEAR(std::hypot(w.robot(Team::Home, 1).vx, w.robot(Team::Home, 1).vy), 0.0, 1e-5);
}

// limit_drive by its plain definition: every norm taken as a root.
DriveState limit_drive_with_roots(const DriveState& current, double theta, const DriveCommand& cmd,
                                  const RobotParams& p, bool holding_ball, double dt) {
  const auto n = [](Vec2 v) { return std::sqrt(v.x * v.x + v.y * v.y); };
  const auto clamp = [&](Vec2 v, double max) {
    if (!(n(v) > max)) return v;
    const double k = max / n(v);
    return Vec2{k * v.x, k * v.y};
  };
  Vec2 local{cmd.vx, cmd.vy};
  double omega = cmd.omega;
  if (!std::isfinite(local.x) || !std::isfinite(local.y)) local = {};
  if (!std::isfinite(omega)) omega = 0.0;
  local = clamp(local, p.max_speed);
  double max_omega = p.max_omega, accel = p.max_accel, brake = p.max_brake;
  if (holding_ball) {
    local.x = std::clamp(local.x, -p.with_ball_sideways, p.with_ball_forward);
    local.y = std::clamp(local.y, -p.with_ball_sideways, p.with_ball_sideways);
    max_omega = std::min(max_omega, p.with_ball_omega);
    accel = std::min(accel, p.with_ball_accel);
    brake = std::min(brake, p.with_ball_accel);
  }
  const double c = std::cos(theta), s = std::sin(theta);
  const Vec2 desired{c * local.x - s * local.y, s * local.x + c * local.y};
  const Vec2 change{desired.x - current.v.x, desired.y - current.v.y};
  const double limit = (n(desired) > n(current.v) ? accel : brake) * dt;
  const Vec2 step = clamp(change, limit);
  DriveState next;
  next.v = {current.v.x + step.x, current.v.y + step.y};
  if (n(next.v) > p.max_speed && n(next.v) > n(current.v)) next.v = current.v;
  omega = std::clamp(omega, -max_omega, max_omega);
  next.omega =
      current.omega + std::clamp(omega - current.omega, -p.max_alpha * dt, p.max_alpha * dt);
  return next;
}

TEST(DriveLimits, SquaredPreTestsGiveTheSameMotionBitForBit) {
  // The limits compare squared speeds unless they are within 1e-9 of a bound: the same motion
  // as taking every root, for commands within, at and beyond the limits, from rest and moving.
  const RobotParams p = quiet_params().robot;
  RandomStream rng(2027);
  const double dt = 0.005;
  for (int k = 0; k < 20000; ++k) {
    DriveState current;
    const double a = 2.0 * kPi * rng.uniform();
    const double speed = k % 5 == 0 ? 0.0 : k % 7 == 0 ? p.max_speed : 7.0 * rng.uniform();
    current.v = {speed * std::cos(a), speed * std::sin(a)};
    current.omega = 12.0 * rng.uniform() - 6.0;
    DriveCommand cmd;
    const double b = 2.0 * kPi * rng.uniform();
    // On the speed limit exactly, just off it, or anywhere.
    const double want =
        k % 3 == 0 ? p.max_speed * (1.0 + (rng.uniform() - 0.5) * 1e-12) : 8.0 * rng.uniform();
    cmd.vx = want * std::cos(b);
    cmd.vy = want * std::sin(b);
    if (k % 11 == 0) {  // the command equals the current motion (in the robot frame)
      cmd.vx = current.v.x;
      cmd.vy = current.v.y;
    }
    cmd.omega = 20.0 * rng.uniform() - 10.0;
    const double theta = k % 11 == 0 ? 0.0 : 2.0 * kPi * rng.uniform() - kPi;
    const bool ball = k % 4 == 0;
    const DriveState x = limit_drive(current, theta, cmd, p, ball, dt);
    const DriveState y = limit_drive_with_roots(current, theta, cmd, p, ball, dt);
    EXPECT_EQ(x.v.x, y.v.x) << k;
    EXPECT_EQ(x.v.y, y.v.y) << k;
    EXPECT_EQ(x.omega, y.omega) << k;
  }
}

}  // namespace
}  // namespace mslsim::engine::testing
