#include "agents/housing.h"

#include <cmath>

namespace mslsim::agents {

PushSurfaces push_surfaces(const HousingOutline& housing) {
  PushSurfaces out;
  for (int k = 0; k < kPushSurfaceCount; ++k) {
    const auto& a = housing[housing_face(k)];
    const auto& b = housing[(housing_face(k) + 1) % kHousingVertices];
    const double dx = b[0] - a[0], dy = b[1] - a[1];
    out.faces[k].centre = strategy::Vec2(0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]));
    out.faces[k].normal_angle = std::atan2(-dx, dy);  // (dy, -dx) rotated: outward for CCW order
    out.half_length[k] = 0.5 * std::hypot(dx, dy);
  }
  out.list.assign(out.faces.begin(), out.faces.end());
  return out;
}

const PushSurfaces& push_surfaces(const RobotBelief& robot) {
  thread_local HousingOutline key{};
  thread_local PushSurfaces memo;
  thread_local bool known = false;
  if (!known || key != robot.housing) {
    key = robot.housing;
    memo = push_surfaces(key);
    known = true;
  }
  return memo;
}

}  // namespace mslsim::agents
