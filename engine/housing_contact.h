// Circle (ball) against the convex robot housing, in the robot frame (internal).
#pragma once

#include <optional>

#include "messages/messages.h"

namespace mslsim::engine {

struct HousingContact {
  int face = -1;       // kHousingOutline face whose region the ball centre is in
  Vec2 normal;         // unit, out of the housing towards the ball centre (robot frame)
  Vec2 point;          // closest point of the housing to the ball centre (robot frame)
  double depth = 0.0;  // overlap of the ball with the housing, m (> 0 when touching)
};

// The contact of a ball of `radius` centred at `centre` (robot frame) with the housing, or
// nothing when they are apart. A centre inside the housing gets the face of least penetration.
std::optional<HousingContact> housing_contact(Vec2 centre, double radius);

// Area of the housing outline, m^2 (for the Box2D density that gives the robot's mass).
double housing_area();

}  // namespace mslsim::engine
