// b2CollidePolygons overridden (see box2d_collide.h). Box2D 2.4.1's definition starts:
//   manifold->pointCount = 0; totalRadius = rA + rB;
//   separationA = b2FindMaxSeparation(A, B) (the greatest, over A's faces, of the least
//   n_i . (v_j - a_i) over B's vertices); if (separationA > totalRadius) return;
//   the same with B's faces; if (separationB > totalRadius) return; ... (clipping)
#include "engine/box2d_collide.h"

#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace mslsim::engine {

int box2d_collide_override_linked() { return 1; }

namespace {

using CollidePolygons = void (*)(b2Manifold*, const b2PolygonShape*, const b2Transform&, const b2PolygonShape*,
                                 const b2Transform&);

// The library's definition: the next one after this program's in the dynamic linker's order.
CollidePolygons library_definition() {
  static const CollidePolygons f = [] {
    void* p = dlsym(RTLD_NEXT, "_Z17b2CollidePolygonsP10b2ManifoldPK14b2PolygonShapeRK11b2TransformS3_S6_");
    if (p == nullptr) {
      std::fprintf(stderr, "mslsim: libbox2d's b2CollidePolygons not found under the override\n");
      std::abort();
    }
    CollidePolygons g = nullptr;
    std::memcpy(&g, &p, sizeof g);
    return g;
  }();
  return f;
}

// Polygon 2's points in polygon 1's frame: xf1^T (xf2 v) (b2MulT of the two, as the library
// composes them).
struct Relative {
  b2Transform xf;
  Relative(const b2Transform& xf1, const b2Transform& xf2) : xf(b2MulT(xf1, xf2)) {}
  b2Vec2 operator()(const b2Vec2& v) const { return b2Mul(xf, v); }
};

// Does the face of polygon 1 that points most towards polygon 2's centroid leave all of polygon 2
// farther than `limit` beyond it? (Its least vertex separation is a lower bound of
// b2FindMaxSeparation's greatest.)
bool face_separates(const b2PolygonShape& p1, const b2Transform& xf1, const b2PolygonShape& p2, const b2Transform& xf2,
                    float limit) {
  const Relative to1(xf1, xf2);
  const b2Vec2 towards = to1(p2.m_centroid) - p1.m_centroid;
  int32 best = 0;
  float most = b2Dot(p1.m_normals[0], towards);
  for (int32 i = 1; i < p1.m_count; ++i) {
    const float along = b2Dot(p1.m_normals[i], towards);
    if (along > most) {
      most = along;
      best = i;
    }
  }
  const b2Vec2 n = p1.m_normals[best], a = p1.m_vertices[best];
  for (int32 j = 0; j < p2.m_count; ++j)
    if (!(b2Dot(n, to1(p2.m_vertices[j]) - a) > limit)) return false;
  return true;
}

}  // namespace

bool surely_apart(const b2PolygonShape& a, const b2Transform& xf_a, const b2PolygonShape& b, const b2Transform& xf_b) {
  // The library measures in float in B's frame, this in float in A's (or B's): each some 1e-6 m
  // of rounding on a field (positions to 10 m, shapes to 1 m); 1e-4 m (and 1e-5 relative to the
  // positions) is far above both.
  const float place = std::max(std::max(std::abs(xf_a.p.x), std::abs(xf_a.p.y)), std::max(std::abs(xf_b.p.x), std::abs(xf_b.p.y)));
  const float limit = a.m_radius + b.m_radius + 1e-4f + 1e-5f * place;
  return face_separates(a, xf_a, b, xf_b, limit) || face_separates(b, xf_b, a, xf_a, limit);
}

void library_collide_polygons(b2Manifold* manifold, const b2PolygonShape* a, const b2Transform& xf_a,
                              const b2PolygonShape* b, const b2Transform& xf_b) {
  library_definition()(manifold, a, xf_a, b, xf_b);
}

}  // namespace mslsim::engine

void b2CollidePolygons(b2Manifold* manifold, const b2PolygonShape* polyA, const b2Transform& xfA,
                       const b2PolygonShape* polyB, const b2Transform& xfB) {
  if (mslsim::engine::surely_apart(*polyA, xfA, *polyB, xfB)) {
    manifold->pointCount = 0;  // what the library sets before either early return, and nothing else
    return;
  }
  mslsim::engine::library_collide_polygons(manifold, polyA, xfA, polyB, xfB);
}
