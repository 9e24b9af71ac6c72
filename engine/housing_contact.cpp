#include "engine/housing_contact.h"

#include <cmath>
#include <limits>

#include "engine/engine.h"
#include "engine/vec2_math.h"

namespace mslsim::engine {

namespace {

Vec2 outward_normal(int face) {
  const Vec2 a = kHousingOutline[face];
  const Vec2 b = kHousingOutline[(face + 1) % kHousingFaces];
  const Vec2 e = b - a;
  const double len = norm(e);
  return {e.y / len, -e.x / len};  // counter-clockwise outline: outside is to the right
}

}  // namespace

std::optional<HousingContact> housing_contact(Vec2 centre, double radius) {
  // Separating axis over the faces, then the Voronoi region of the best face (as Box2D's
  // b2CollidePolygonAndCircle does).
  int best = 0;
  double best_sep = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < kHousingFaces; ++i) {
    const double sep = dot(outward_normal(i), centre - kHousingOutline[i]);
    if (sep > radius) return std::nullopt;
    if (sep > best_sep) {
      best_sep = sep;
      best = i;
    }
  }
  const Vec2 a = kHousingOutline[best];
  const Vec2 b = kHousingOutline[(best + 1) % kHousingFaces];
  const Vec2 n = outward_normal(best);
  if (best_sep <= 0.0) {  // centre inside: push out through the face of least penetration
    return HousingContact{best, n, centre - best_sep * n, radius - best_sep};
  }
  const double along_a = dot(centre - a, b - a);
  const double along_b = dot(centre - b, a - b);
  if (along_a <= 0.0 || along_b <= 0.0) {  // vertex region
    const Vec2 v = along_a <= 0.0 ? a : b;
    const Vec2 d = centre - v;
    const double dist = norm(d);
    if (dist > radius) return std::nullopt;
    return HousingContact{best, (1.0 / dist) * d, v, radius - dist};
  }
  return HousingContact{best, n, centre - best_sep * n, radius - best_sep};
}

double housing_area() {
  double twice = 0.0;
  for (int i = 0; i < kHousingFaces; ++i)
    twice += cross(kHousingOutline[i], kHousingOutline[(i + 1) % kHousingFaces]);
  return 0.5 * twice;
}

}  // namespace mslsim::engine
