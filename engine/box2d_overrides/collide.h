// b2CollidePolygons overridden (collide.cpp), as b2TimeOfImpact is (time_of_impact.h): Box2D
// calls it every step for each pair of housing halves whose broad-phase boxes overlap (two
// robots near each other), and nearly always finds them apart: it sets the manifold's point
// count to 0 and returns as soon as one polygon's faces separate the other by more than their
// radii (b2FindMaxSeparation over every face of A, then of B; its share of a corner batch in
// README.md here). The override measures that separation first along one face only, the face of
// each polygon that looks most towards the other's centroid (surely_apart); when it already
// exceeds the radii (and a rounding margin), the library's greatest separation does too, and the
// override does what the library then does: point count 0, nothing else touched. Otherwise it
// calls the library's own function.
//
// b2CollideEdgeAndPolygon likewise (a housing half near a net or the barrier): Box2D 2.4.1 sets
// the point count to 0 and returns when the polygon lies beyond the edge's line, on either side,
// by more than the radii (b2ComputeEdgeSeparation, after turning every vertex and normal into
// the edge's frame); the override tests that side alone (surely_beside) before calling it.
#pragma once

#include <box2d/b2_collision.h>
#include <box2d/b2_edge_shape.h>
#include <box2d/b2_polygon_shape.h>

namespace mslsim::engine {

// True only if b2CollidePolygons leaves no manifold point: a face of A (or of B), the one whose
// outward normal points most towards the other polygon's centroid, has every vertex of the other
// polygon farther beyond it than the two radii and a rounding margin. False says nothing.
bool surely_apart(const b2PolygonShape& a, const b2Transform& xf_a, const b2PolygonShape& b,
                  const b2Transform& xf_b);

// True only if b2CollideEdgeAndPolygon leaves no manifold point: every vertex of the polygon lies
// on the same side of the edge's line, farther from it than the two radii and a rounding margin.
// False says nothing.
bool surely_beside(const b2EdgeShape& edge, const b2Transform& xf_edge,
                   const b2PolygonShape& polygon, const b2Transform& xf_polygon);

// The library's b2CollideEdgeAndPolygon itself, for tests.
void library_collide_edge_and_polygon(b2Manifold* manifold, const b2EdgeShape* edge,
                                      const b2Transform& xf_edge, const b2PolygonShape* polygon,
                                      const b2Transform& xf_polygon);

// The library's b2CollidePolygons itself (libbox2d's definition, under the override), for tests.
void library_collide_polygons(b2Manifold* manifold, const b2PolygonShape* a,
                              const b2Transform& xf_a, const b2PolygonShape* b,
                              const b2Transform& xf_b);

}  // namespace mslsim::engine
