// The robot housing as Box2D has it (internal): the 10-sided outline (engine.h, kHousingOutline)
// cut along the robot's x axis into two convex halves, since a Box2D polygon has at most 8
// vertices. Used by the World, the Box2D baseline and the overrides' tests alike.
#pragma once

#include <array>

#include <box2d/b2_polygon_shape.h>

#include "engine/engine.h"

namespace mslsim::engine {

// The left half (y >= 0) first, then the right one.
inline std::array<b2PolygonShape, 2> housing_halves() {
  std::array<b2PolygonShape, 2> halves;
  const double sides[2] = {1.0, -1.0};
  for (int h = 0; h < 2; ++h) {
    const auto at = [](double x, double y) {
      return b2Vec2(static_cast<float>(x), static_cast<float>(y));
    };
    b2Vec2 v[7];
    int n = 0;
    v[n++] = at(kHousingOutline[1].x, 0.0);
    for (int k = 1; k <= 5; ++k) v[n++] = at(kHousingOutline[k].x, sides[h] * kHousingOutline[k].y);
    v[n++] = at(kHousingOutline[5].x, 0.0);
    halves[h].Set(v, n);
  }
  return halves;
}

}  // namespace mslsim::engine
