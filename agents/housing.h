// What the agents believe about their own robot's shape: the housing outline of DESIGN §3
// (the Falcons robot model, whose robots derive from Tech United's), its flat faces being the
// push surfaces (thesis Fig. 1.1, §3.3.2.3 "surface offset"). The mouth is on the front face.
#pragma once

#include <array>
#include <cmath>
#include <vector>

#include "strategy/strategy.h"

namespace mslsim::agents {

// Counter-clockwise, robot frame (x forward), m. Source: DESIGN §3 housing outline.
inline constexpr std::array<std::array<double, 2>, 10> kHousing{{
    {0.258, -0.066}, {0.258, 0.066}, {0.216, 0.177}, {0.074, 0.259}, {-0.110, 0.227},
    {-0.259, 0.150}, {-0.259, -0.150}, {-0.110, -0.227}, {0.074, -0.259}, {0.216, -0.177},
}};

// The faces a ball can be pushed with: all but the front face and its two neighbours, whose
// contact points lie within the ball handler's reach (the mouth would take the ball instead).
// Outward normals from the counter-clockwise order.
inline constexpr int kPushSurfaceCount = 7;
inline std::array<strategy::PushSurface, kPushSurfaceCount> push_surfaces() {
  std::array<strategy::PushSurface, kPushSurfaceCount> out{};
  int k = 0;
  for (int i = 2; i <= 8; ++i) {
    const auto& a = kHousing[i];
    const auto& b = kHousing[(i + 1) % 10];
    const double dx = b[0] - a[0], dy = b[1] - a[1];
    out[k].centre = strategy::Vec2(0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]));
    out[k].normal_angle = std::atan2(-dx, dy);  // (dy, -dx) rotated: outward for CCW order
    ++k;
  }
  return out;
}

// Half the length of push surface k (its centre is the planned contact; the ball may land this
// far along it before the vertex region turns the normal).
inline double push_surface_half_length(int k) {
  const auto& a = kHousing[k + 2];
  const auto& b = kHousing[(k + 3) % 10];
  return 0.5 * std::hypot(b[0] - a[0], b[1] - a[1]);
}

// The same, as the vector strategy::PushSituation takes (built once).
inline const std::vector<strategy::PushSurface>& push_surfaces_vector() {
  static const std::vector<strategy::PushSurface> list = [] {
    const auto a = push_surfaces();
    return std::vector<strategy::PushSurface>(a.begin(), a.end());
  }();
  return list;
}

}  // namespace mslsim::agents
