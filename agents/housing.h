// What the agents believe about their own robot's shape: the housing outline of their
// parameters (agents.robot.housing, the engine's robot housing of docs/design.md §3: the Falcons
// robot model, whose robots derive from Tech United's), its flat faces being the push surfaces
// (thesis Fig. 1.1, §3.3.2.3 "surface offset"). The mouth is on the front face.
#pragma once

#include <array>
#include <vector>

#include "agents/params.h"
#include "strategy/strategy.h"

namespace mslsim::agents {

// The faces a ball can be pushed with: all but the front face and its two neighbours, whose
// contact points lie within the ball handler's reach (the mouth would take the ball instead).
// Outward normals from the counter-clockwise order.
inline constexpr int kPushSurfaceCount = 7;
// Push surface k is the housing's face kFirstPushFace + k (face i: vertex i to vertex i + 1).
inline constexpr int kFirstPushFace = 2;
constexpr int housing_face(int surface) { return surface < 0 ? -1 : kFirstPushFace + surface; }
struct PushSurfaces {
  std::array<strategy::PushSurface, kPushSurfaceCount> faces{};
  // Half the length of each (its centre is the planned contact; the ball may land this far
  // along it before the vertex region turns the normal).
  std::array<double, kPushSurfaceCount> half_length{};
  std::vector<strategy::PushSurface> list;  // the faces, as strategy::PushSituation takes them
};
PushSurfaces push_surfaces(const HousingOutline& housing);
// The push surfaces of `robot`'s housing, worked out once for a housing (each thread keeps the
// last one it was asked for: the two teams' housings are the same).
const PushSurfaces& push_surfaces(const RobotBelief& robot);

}  // namespace mslsim::agents
