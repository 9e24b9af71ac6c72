// The robot housing (engine/housing_contact.h): its outline convex, counter-clockwise and within
// the 0.52 m footprint (docs/design.md §3), and the ball's contact with it by hand-worked cases.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/housing_contact.h"
#include "engine_test_support.h"

namespace mslsim::engine::testing {
namespace {

TEST(Housing, OutlineIsConvexCounterClockwiseAndWithinTheFootprint) {
  for (int i = 0; i < kHousingFaces; ++i) {
    const Vec2 a = kHousingOutline[i], b = kHousingOutline[(i + 1) % kHousingFaces],
               c = kHousingOutline[(i + 2) % kHousingFaces];
    EXPECT_GT((b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x), 0.0) << "vertex " << i + 1;
    EXPECT_LE(std::abs(a.x), 0.26);
    EXPECT_LE(std::abs(a.y), 0.26);
  }
  // Shoelace by hand of the housing outline (docs/design.md §3) is about 0.22 m^2 (a 0.517 x 0.518
  // box less corners).
  EXPECT_GT(housing_area(), 0.18);
  EXPECT_LT(housing_area(), 0.517 * 0.518);
}

TEST(Housing, ContactGeometryOfFacesVerticesAndInside) {
  // In front of the mouth, 1 cm overlap.
  auto c = housing_contact({0.258 + 0.10, 0.0}, 0.11);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->face, kFrontFace);
  EXPECT_NEAR(c->normal.x, 1.0, 1e-12);
  EXPECT_NEAR(c->depth, 0.01, 1e-12);
  // Behind the back face, apart.
  EXPECT_FALSE(housing_contact({-0.259 - 0.12, 0.0}, 0.11));
  EXPECT_EQ(housing_contact({-0.259 - 0.10, 0.0}, 0.11)->face, 5);
  // Beyond the front-left vertex along the diagonal: the normal points from the vertex.
  const Vec2 v = kHousingOutline[1];
  c = housing_contact({v.x + 0.07, v.y + 0.01}, 0.11);
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->normal.x, 0.07 / std::hypot(0.07, 0.01), 1e-12);
  EXPECT_NEAR(c->depth, 0.11 - std::hypot(0.07, 0.01), 1e-12);
  // Centre inside, nearest the front face: pushed out through it.
  c = housing_contact({0.2, 0.0}, 0.11);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->face, kFrontFace);
  EXPECT_NEAR(c->depth, 0.11 + 0.058, 1e-12);
}

}  // namespace
}  // namespace mslsim::engine::testing
