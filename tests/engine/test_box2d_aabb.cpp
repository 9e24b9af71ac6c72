// The b2PolygonShape::ComputeAABB override (engine/box2d_aabb.h) gives the library's bounds bit
// for bit: Box2D 2.4's definition, stated directly, over random polygons and transforms.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <random>

#include <box2d/b2_collision.h>
#include <box2d/b2_math.h>
#include <box2d/b2_polygon_shape.h>

#include "engine/box2d_aabb.h"

namespace mslsim::engine::testing {
namespace {

// Box2D 2.4's b2PolygonShape::ComputeAABB (b2_polygon_shape.cpp), scalar.
b2AABB aabb_by_definition(const b2PolygonShape& s, const b2Transform& xf) {
  b2Vec2 lower = b2Mul(xf, s.m_vertices[0]);
  b2Vec2 upper = lower;
  for (int32 i = 1; i < s.m_count; ++i) {
    const b2Vec2 v = b2Mul(xf, s.m_vertices[i]);
    lower = b2Min(lower, v);
    upper = b2Max(upper, v);
  }
  const b2Vec2 r(s.m_radius, s.m_radius);
  b2AABB out;
  out.lowerBound = lower - r;
  out.upperBound = upper + r;
  return out;
}

std::uint32_t bits(float f) { return std::bit_cast<std::uint32_t>(f); }

TEST(Box2dAabb, PolygonBoundsAreTheLibrarysBitForBit) {
  EXPECT_EQ(box2d_aabb_override_linked(), 1);
  std::mt19937_64 rng(20261217);
  std::uniform_real_distribution<float> coord(-0.4f, 0.4f), place(-12.0f, 12.0f), angle(-7.0f, 7.0f);
  for (int k = 0; k < 20000; ++k) {
    b2PolygonShape shape;
    if (k % 5 == 0) {
      shape.SetAsBox(0.1f + std::abs(coord(rng)), 0.1f + std::abs(coord(rng)));
    } else {
      b2Vec2 v[b2_maxPolygonVertices];
      const int n = 3 + k % (b2_maxPolygonVertices - 2);
      for (int i = 0; i < n; ++i) {
        const float a = 6.2831853f * static_cast<float>(i) / static_cast<float>(n) + 0.3f * coord(rng);
        const float r = 0.2f + std::abs(coord(rng));
        v[i].Set(r * std::cos(a), r * std::sin(a));
      }
      shape.Set(v, n);
    }
    // Now and then a radius of 0 (the override then keeps the library's order: a zero's sign),
    // and a vertex on an axis so that a transformed coordinate can be an exact zero.
    if (k % 13 == 0) shape.m_radius = 0.0f;
    if (k % 3 == 0) shape.m_vertices[0].Set(0.0f, shape.m_vertices[0].y);
    b2Transform xf;
    // Now and then a position or rotation of exact zeros (signed zeros in the products).
    xf.Set(k % 7 == 0 ? b2Vec2(0.0f, -0.0f) : b2Vec2(place(rng), place(rng)), k % 11 == 0 ? 0.0f : angle(rng));
    b2AABB got;
    shape.ComputeAABB(&got, xf, 0);
    const b2AABB want = aabb_by_definition(shape, xf);
    ASSERT_EQ(bits(got.lowerBound.x), bits(want.lowerBound.x)) << k;
    ASSERT_EQ(bits(got.lowerBound.y), bits(want.lowerBound.y)) << k;
    ASSERT_EQ(bits(got.upperBound.x), bits(want.upperBound.x)) << k;
    ASSERT_EQ(bits(got.upperBound.y), bits(want.upperBound.y)) << k;
  }
}

}  // namespace
}  // namespace mslsim::engine::testing
