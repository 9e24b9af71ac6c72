// (3.28) surface offset and ball-diameter correction: from a POI to the robot's target pose.
#include <cmath>

#include "strategy/strategy.h"

namespace mslsim::strategy {

RobotPose pose_for_push(const Vec2& poi, double phi_s, const PushSurface& surface,
                        double ball_radius) {
  // The surface's outward normal in the global frame is R(-phi_s) (0, 1).
  const Vec2 normal(std::sin(phi_s), std::cos(phi_s));
  RobotPose pose;
  pose.heading = wrap_angle(std::atan2(normal.y(), normal.x()) - surface.normal_angle);  // phi_f
  const double c = std::cos(pose.heading), s = std::sin(pose.heading);
  const Vec2 t_f(c * surface.centre.x() - s * surface.centre.y(),
                 s * surface.centre.x() + c * surface.centre.y());
  const Vec2 t_b = normal * ball_radius;
  pose.pos = poi - (t_f + t_b);  // (3.28): t = t_f + t_b
  return pose;
}

}  // namespace mslsim::strategy
