// The one place where global coordinates become team coordinates and back (docs/design.md §2).
// In its team frame every agent attacks +y: the home frame is the global frame, the away frame
// is the global frame turned by pi. Positions and velocities rotate alike; headings add pi.
// Robot-frame drive commands need no conversion (they are relative to the robot itself).
#pragma once

#include <cmath>
#include <numbers>

#include <Eigen/Core>

#include "messages/messages.h"

namespace mslsim::agents {

using V2 = Eigen::Vector2d;

// Wrap an angle to (-pi, pi].
inline double wrap_angle(double a) {
  constexpr double kPi = std::numbers::pi;
  while (a > kPi) a -= 2.0 * kPi;
  while (a <= -kPi) a += 2.0 * kPi;
  return a;
}

class TeamFrame {
 public:
  explicit TeamFrame(Team team) : sign_(team == Team::Home ? 1.0 : -1.0) {}

  V2 point(const Vec2& global) const { return {sign_ * global.x, sign_ * global.y}; }
  V2 point(double gx, double gy) const { return {sign_ * gx, sign_ * gy}; }
  V2 vector(const Vec2& global) const { return point(global); }  // a rotation by pi is linear
  double heading(double global_theta) const {
    return sign_ > 0.0 ? wrap_angle(global_theta) : wrap_angle(global_theta + std::numbers::pi);
  }

  Vec2 to_global(const V2& team) const { return {sign_ * team.x(), sign_ * team.y()}; }
  double heading_to_global(double team_theta) const { return heading(team_theta); }

  bool flipped() const { return sign_ < 0.0; }

 private:
  double sign_;
};

// Global velocity to the robot's own frame (x forward, y left) for a DriveCommand; the team
// frame works as well as the global one here, as long as velocity and heading share a frame.
inline V2 to_robot_frame(const V2& v, double heading) {
  const double c = std::cos(heading), s = std::sin(heading);
  return {c * v.x() + s * v.y(), -s * v.x() + c * v.y()};
}
inline V2 from_robot_frame(const V2& v, double heading) {
  const double c = std::cos(heading), s = std::sin(heading);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

}  // namespace mslsim::agents
