// b2PolygonShape::ComputeAABB overridden (see box2d_aabb.h). Box2D 2.4's definition
// (b2_polygon_shape.cpp):
//   lower = upper = b2Mul(xf, v[0]); for each further vertex v = b2Mul(xf, v[i]):
//   lower = b2Min(lower, v), upper = b2Max(upper, v); then lower - r, upper + r (r = m_radius),
// with b2Mul(xf, v) = ((c vx - s vy) + px, (s vx + c vy) + py) and b2Min(a, b) = a < b ? a : b.
#include "engine/box2d_aabb.h"

#include <emmintrin.h>

#include <box2d/b2_collision.h>
#include <box2d/b2_polygon_shape.h>

namespace mslsim::engine {

int box2d_aabb_override_linked() { return 1; }

}  // namespace mslsim::engine

void b2PolygonShape::ComputeAABB(b2AABB* aabb, const b2Transform& xf, int32 childIndex) const {
  B2_NOT_USED(childIndex);
  // Lanes (x, y, -, -): x = (c vx) - (s vy) + px and y = (s vx) - ((-c) vy) + py, the library's
  // operations in its order (a - ((-c) b) is a + c b exactly: negation is exact and commutes
  // with the rounding). minps / maxps are b2Min / b2Max exactly (a < b ? a : b, a > b ? a : b),
  // taken in the library's order too (which of two equal zeros is kept depends on it).
  const __m128 cs = _mm_setr_ps(xf.q.c, xf.q.s, 0.0f, 0.0f);
  const __m128 sn = _mm_setr_ps(xf.q.s, -xf.q.c, 0.0f, 0.0f);
  const __m128 p = _mm_setr_ps(xf.p.x, xf.p.y, 0.0f, 0.0f);
  const auto world = [&](const b2Vec2& v) {
    return _mm_add_ps(_mm_sub_ps(_mm_mul_ps(cs, _mm_set1_ps(v.x)), _mm_mul_ps(sn, _mm_set1_ps(v.y))), p);
  };
  __m128 lower = world(m_vertices[0]);
  __m128 upper = lower;
  for (int32 i = 1; i < m_count; ++i) {
    const __m128 v = world(m_vertices[i]);
    lower = _mm_min_ps(lower, v);
    upper = _mm_max_ps(upper, v);
  }
  const __m128 r = _mm_set1_ps(m_radius);
  alignas(16) float lo[4], hi[4];
  _mm_store_ps(lo, _mm_sub_ps(lower, r));
  _mm_store_ps(hi, _mm_add_ps(upper, r));
  aabb->lowerBound.Set(lo[0], lo[1]);
  aabb->upperBound.Set(hi[0], hi[1]);
}
