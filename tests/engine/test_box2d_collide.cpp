// The b2CollidePolygons override (engine/box2d_overrides/collide.h) leaves every manifold as the
// library's: surely_apart holds only when the library's own b2CollidePolygons finds no point, and
// then the override's manifold is the library's byte for byte (the point count 0, the rest
// untouched), over random housing-like halves and boxes placed near each other.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include <box2d/b2_collision.h>
#include <box2d/b2_edge_shape.h>
#include <box2d/b2_polygon_shape.h>

#include "engine/box2d_overrides/collide.h"

namespace mslsim::engine::testing {
namespace {

b2PolygonShape random_polygon(std::mt19937_64& rng, int k) {
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  b2PolygonShape shape;
  if (k % 4 == 0) {
    shape.SetAsBox(0.05f + 0.2f * std::abs(unit(rng)), 0.05f + 0.2f * std::abs(unit(rng)),
                   b2Vec2(0.1f * unit(rng), 0.1f * unit(rng)), unit(rng));
    return shape;
  }
  b2Vec2 v[b2_maxPolygonVertices];
  const int n = 3 + k % (b2_maxPolygonVertices - 2);
  for (int i = 0; i < n; ++i) {
    // Now and then a half disc (a housing half: the cut face through the origin).
    const float span = k % 3 == 0 ? 3.1415926f : 6.2831853f;
    const float a = span * static_cast<float>(i) / static_cast<float>(k % 3 == 0 ? n - 1 : n) +
                    0.1f * unit(rng);
    const float r = 0.1f + 0.15f * std::abs(unit(rng));
    v[i].Set(r * std::cos(a), r * std::sin(a));
  }
  shape.Set(v, n);
  return shape;
}

// One random case: the override against the library's own function. The same garbage in both
// manifolds first: what the library leaves untouched must stay so.
struct Tally {
  int sure = 0, apart = 0, touching = 0;
};
template <typename Library, typename Override>
void compare_once(int k, bool surely, Tally& tally, Library library_call, Override override_call) {
  b2Manifold library, got;
  std::memset(static_cast<void*>(&library), 0x5a, sizeof library);
  std::memset(static_cast<void*>(&got), 0x5a, sizeof got);
  library_call(&library);
  override_call(&got);
  if (surely) {
    ASSERT_EQ(library.pointCount, 0) << k;
  }
  ASSERT_EQ(std::memcmp(&library, &got, sizeof library), 0) << k;
  tally.sure += surely ? 1 : 0;
  tally.apart += library.pointCount == 0 ? 1 : 0;
  tally.touching += library.pointCount > 0 ? 1 : 0;
}

TEST(Box2dCollide, SurelyApartOnlyWhenTheLibraryFindsNoPoint) {
  std::mt19937_64 rng(20261224);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f), place(-10.0f, 10.0f), gap(0.0f, 0.9f);
  Tally tally;
  for (int k = 0; k < 20000; ++k) {
    const b2PolygonShape a = random_polygon(rng, k), b = random_polygon(rng, k / 7 + 3);
    b2Transform xf_a, xf_b;
    xf_a.Set(b2Vec2(place(rng), place(rng)), 7.0f * unit(rng));
    const float dir = 3.1415926f * unit(rng);
    xf_b.Set(xf_a.p + gap(rng) * b2Vec2(std::cos(dir), std::sin(dir)), 7.0f * unit(rng));
    compare_once(
        k, surely_apart(a, xf_a, b, xf_b), tally,
        [&](b2Manifold* m) { library_collide_polygons(m, &a, xf_a, &b, xf_b); },
        [&](b2Manifold* m) { b2CollidePolygons(m, &a, xf_a, &b, xf_b); });
    if (HasFatalFailure()) return;
  }
  EXPECT_GT(tally.touching, 2000);
  EXPECT_GT(tally.sure, tally.apart / 2);
}

// The same for b2CollideEdgeAndPolygon: surely_beside holds only when the library finds no point,
// and the override's manifold is the library's byte for byte, over random two-sided edges (nets)
// and one-sided chain edges (the barrier) with housing-like halves and boxes near them.
TEST(Box2dCollide, SurelyBesideOnlyWhenTheLibraryFindsNoPoint) {
  std::mt19937_64 rng(20261225);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f), place(-10.0f, 10.0f), gap(0.0f, 0.6f);
  Tally tally;
  for (int k = 0; k < 20000; ++k) {
    const b2PolygonShape polygon = random_polygon(rng, k);
    b2EdgeShape edge;
    const b2Vec2 v1(place(rng), place(rng));
    const float a = 3.1415926f * unit(rng), len = 0.2f + 3.0f * std::abs(unit(rng));
    const b2Vec2 d(std::cos(a), std::sin(a));
    const b2Vec2 v2 = v1 + len * d;
    if (k % 2 == 0) {
      edge.SetTwoSided(v1, v2);
    } else {
      edge.SetOneSided(v1 - d, v1, v2, v2 + d);
    }
    b2Transform xf_edge;
    xf_edge.Set(k % 3 == 0 ? b2Vec2(0.0f, 0.0f) : b2Vec2(unit(rng), unit(rng)),
                k % 3 == 0 ? 0.0f : unit(rng));
    // The polygon beside the edge (either side), somewhere along it or past an end.
    const b2Vec2 normal(d.y, -d.x);
    const float t = -0.3f + 1.6f * std::abs(unit(rng));
    b2Transform xf_polygon;
    xf_polygon.Set(
        b2Mul(xf_edge, v1 + t * len * d + (k % 4 < 2 ? 1.0f : -1.0f) * gap(rng) * normal),
        7.0f * unit(rng));
    compare_once(
        k, surely_beside(edge, xf_edge, polygon, xf_polygon), tally,
        [&](b2Manifold* m) {
          library_collide_edge_and_polygon(m, &edge, xf_edge, &polygon, xf_polygon);
        },
        [&](b2Manifold* m) { b2CollideEdgeAndPolygon(m, &edge, xf_edge, &polygon, xf_polygon); });
    if (HasFatalFailure()) return;
  }
  EXPECT_GT(tally.touching, 2000);
  EXPECT_GT(tally.sure, tally.apart / 2);
}

}  // namespace
}  // namespace mslsim::engine::testing
