// b2CollidePolygons overridden (see collide.h). Box2D 2.4.1's definition starts:
//   manifold->pointCount = 0; totalRadius = rA + rB;
//   separationA = b2FindMaxSeparation(A, B) (the greatest, over A's faces, of the least
//   n_i . (v_j - a_i) over B's vertices); if (separationA > totalRadius) return;
//   the same with B's faces; if (separationB > totalRadius) return; ... (clipping)
// and b2CollideEdgeAndPolygon's: manifold->pointCount = 0; the polygon into the edge's frame;
//   normal1 = the edge's unit right normal; (one-sided edges: return if the centroid is behind);
//   edge separation = the greater over +-normal1 of the least n . (v_i - v1); if > radius return.
#include "engine/box2d_overrides/collide.h"

#include <algorithm>
#include <cmath>

#include "engine/box2d_overrides/internal.h"
#include "engine/box2d_overrides/library_definition.h"

namespace mslsim::engine {

namespace {
// This thread's calls of each override, and those it answered itself (internal.h).
thread_local constinit Box2dOverrideCalls polygons_calls{}, edge_calls{};
}  // namespace

namespace box2d_overrides {
void read_collide_calls(Box2dOverrideCounts& out) {
  out[static_cast<int>(Box2dOverride::CollidePolygons)] = polygons_calls;
  out[static_cast<int>(Box2dOverride::CollideEdgeAndPolygon)] = edge_calls;
}
}  // namespace box2d_overrides

namespace {

using CollidePolygons = void (*)(b2Manifold*, const b2PolygonShape*, const b2Transform&,
                                 const b2PolygonShape*, const b2Transform&);
using CollideEdgeAndPolygon = void (*)(b2Manifold*, const b2EdgeShape*, const b2Transform&,
                                       const b2PolygonShape*, const b2Transform&);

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
bool face_separates(const b2PolygonShape& p1, const b2Transform& xf1, const b2PolygonShape& p2,
                    const b2Transform& xf2, float limit) {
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

// The separation beyond which "no point" is certain for shapes of radii `radii` at xf_a and xf_b.
// The library measures in float in one shape's frame, the shortcuts in another's: each some
// 1e-6 m of rounding on a field (positions to 10 m, shapes to 1 m); 1e-4 m (and 1e-5 relative to
// the positions) is far above both.
float sure_separation(float radii, const b2Transform& xf_a, const b2Transform& xf_b) {
  constexpr float kAbsolute = 1e-4f;  // m
  constexpr float kRelative = 1e-5f;  // of the farther position's largest coordinate
  const float place = std::max(std::max(std::abs(xf_a.p.x), std::abs(xf_a.p.y)),
                               std::max(std::abs(xf_b.p.x), std::abs(xf_b.p.y)));
  return radii + kAbsolute + kRelative * place;
}

}  // namespace

bool surely_apart(const b2PolygonShape& a, const b2Transform& xf_a, const b2PolygonShape& b,
                  const b2Transform& xf_b) {
  const float limit = sure_separation(a.m_radius + b.m_radius, xf_a, xf_b);
  return face_separates(a, xf_a, b, xf_b, limit) || face_separates(b, xf_b, a, xf_a, limit);
}

bool surely_beside(const b2EdgeShape& edge, const b2Transform& xf_edge,
                   const b2PolygonShape& polygon, const b2Transform& xf_polygon) {
  const b2Transform to_edge = b2MulT(xf_edge, xf_polygon);
  b2Vec2 along = edge.m_vertex2 - edge.m_vertex1;
  if (!(along.Normalize() > 0.0f)) return false;
  const b2Vec2 normal(along.y, -along.x);
  // The side of the first vertex; every other must be beyond the radii on that side too.
  const float limit = sure_separation(polygon.m_radius + edge.m_radius, xf_edge, xf_polygon);
  const float side =
      b2Dot(normal, b2Mul(to_edge, polygon.m_vertices[0]) - edge.m_vertex1) > 0.0f ? 1.0f : -1.0f;
  for (int32 i = 0; i < polygon.m_count; ++i)
    if (!(side * b2Dot(normal, b2Mul(to_edge, polygon.m_vertices[i]) - edge.m_vertex1) > limit))
      return false;
  return true;
}

void library_collide_polygons(b2Manifold* manifold, const b2PolygonShape* a,
                              const b2Transform& xf_a, const b2PolygonShape* b,
                              const b2Transform& xf_b) {
  static const auto f = box2d_library_definition<CollidePolygons>(
      "_Z17b2CollidePolygonsP10b2ManifoldPK14b2PolygonShapeRK11b2TransformS3_S6_");
  f(manifold, a, xf_a, b, xf_b);
}

void library_collide_edge_and_polygon(b2Manifold* manifold, const b2EdgeShape* edge,
                                      const b2Transform& xf_edge, const b2PolygonShape* polygon,
                                      const b2Transform& xf_polygon) {
  static const auto f = box2d_library_definition<CollideEdgeAndPolygon>(
      "_Z23b2CollideEdgeAndPolygonP10b2ManifoldPK11b2EdgeShapeRK11b2TransformPK14b2PolygonShapeS6"
      "_");
  f(manifold, edge, xf_edge, polygon, xf_polygon);
}

}  // namespace mslsim::engine

void b2CollidePolygons(b2Manifold* manifold, const b2PolygonShape* polyA, const b2Transform& xfA,
                       const b2PolygonShape* polyB, const b2Transform& xfB) {
  ++mslsim::engine::polygons_calls.calls;
  if (mslsim::engine::surely_apart(*polyA, xfA, *polyB, xfB)) {
    ++mslsim::engine::polygons_calls.decided;
    manifold->pointCount = 0;  // what the library sets before either early return, and nothing else
    return;
  }
  mslsim::engine::library_collide_polygons(manifold, polyA, xfA, polyB, xfB);
}

void b2CollideEdgeAndPolygon(b2Manifold* manifold, const b2EdgeShape* edgeA, const b2Transform& xfA,
                             const b2PolygonShape* polygonB, const b2Transform& xfB) {
  ++mslsim::engine::edge_calls.calls;
  if (mslsim::engine::surely_beside(*edgeA, xfA, *polygonB, xfB)) {
    ++mslsim::engine::edge_calls.decided;
    manifold->pointCount = 0;  // what the library sets before its early returns, and nothing else
    return;
  }
  mslsim::engine::library_collide_edge_and_polygon(manifold, edgeA, xfA, polygonB, xfB);
}
