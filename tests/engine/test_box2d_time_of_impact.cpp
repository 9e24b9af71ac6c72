// The b2TimeOfImpact override (engine/box2d_overrides/time_of_impact.h) answers as the library does
// wherever the answer matters: surely_never_touching holds only when the library's own
// b2TimeOfImpact does not answer e_touching, over random robot-like polygons swept past standing
// edges, posts and boxes.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <box2d/b2_circle_shape.h>
#include <box2d/b2_edge_shape.h>
#include <box2d/b2_polygon_shape.h>
#include <box2d/b2_time_of_impact.h>

#include "engine/box2d_overrides/time_of_impact.h"

namespace mslsim::engine::testing {
namespace {

TEST(Box2dToi, SurelyNeverTouchingOnlyWhenTheLibraryIsNotTouching) {
  std::mt19937_64 rng(20261222);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f), coord(-0.3f, 0.3f), place(-10.0f, 10.0f);
  std::uniform_real_distribution<float> gap(0.0f, 0.4f);
  int sure = 0, not_touching = 0, touching = 0;
  for (int k = 0; k < 20000; ++k) {
    // The mover: a polygon of up to eight vertices with its centre of mass off its origin.
    b2PolygonShape robot;
    b2Vec2 v[b2_maxPolygonVertices];
    const int n = 3 + k % (b2_maxPolygonVertices - 2);
    for (int i = 0; i < n; ++i) {
      const float a = 6.2831853f * static_cast<float>(i) / static_cast<float>(n) + 0.2f * unit(rng);
      const float r = 0.1f + 0.15f * std::abs(unit(rng));
      v[i].Set(0.05f * unit(rng) + r * std::cos(a), r * std::sin(a));
    }
    robot.Set(v, n);
    // The stander: an edge (a net, a barrier side), a post, or a box; at rest where it stands.
    b2EdgeShape edge;
    b2CircleShape post;
    b2PolygonShape box;
    const b2Vec2 at(place(rng), place(rng));
    const b2Shape* standing = nullptr;
    if (k % 3 == 0) {
      const float a = 3.1415926f * unit(rng), len = 0.2f + 3.0f * std::abs(unit(rng));
      edge.SetTwoSided(at, at + len * b2Vec2(std::cos(a), std::sin(a)));
      standing = &edge;
    } else if (k % 3 == 1) {
      post.m_p = at;
      post.m_radius = 0.06f;
      standing = &post;
    } else {
      box.SetAsBox(0.1f + std::abs(coord(rng)), 0.1f + std::abs(coord(rng)), at, unit(rng));
      standing = &box;
    }
    // The mover's sweep: from near the stander (any side, gaps round the touching distance) by
    // up to a few centimetres and a tenth of a radian (now and then not moving at all).
    const b2Vec2 towards(unit(rng), unit(rng));
    b2Sweep moving;
    moving.localCenter.Set(0.05f * unit(rng), 0.05f * unit(rng));
    moving.c0 = at + (0.35f + gap(rng)) * towards;
    moving.a0 = 7.0f * unit(rng);
    const float step = k % 4 == 0 ? 0.0f : 0.03f;
    moving.c = moving.c0 + step * b2Vec2(unit(rng), unit(rng));
    moving.a = moving.a0 + (k % 4 == 0 ? 0.0f : 0.1f * unit(rng));
    moving.alpha0 = 0.0f;
    b2Sweep still;
    still.localCenter.SetZero();
    still.c0 = still.c = b2Vec2(0.0f, 0.0f);
    still.a0 = still.a = 0.0f;
    still.alpha0 = 0.0f;
    b2TOIInput input;
    const bool mover_first = k % 2 == 0;
    (mover_first ? input.proxyA : input.proxyB).Set(&robot, 0);
    (mover_first ? input.proxyB : input.proxyA).Set(standing, 0);
    input.sweepA = mover_first ? moving : still;
    input.sweepB = mover_first ? still : moving;
    input.tMax = k % 5 == 0 ? 0.5f : 1.0f;
    b2TOIOutput library;
    library_time_of_impact(&library, &input);
    const bool surely = surely_never_touching(input);
    if (surely) {
      ASSERT_NE(library.state, b2TOIOutput::e_touching) << k;
    }
    // The override: the library's answer when touching (the only answer SolveTOI reads).
    b2TOIOutput got;
    b2TimeOfImpact(&got, &input);
    ASSERT_EQ(got.state == b2TOIOutput::e_touching, library.state == b2TOIOutput::e_touching) << k;
    if (library.state == b2TOIOutput::e_touching) {
      ASSERT_EQ(got.t, library.t) << k;
    }
    sure += surely ? 1 : 0;
    not_touching += library.state != b2TOIOutput::e_touching ? 1 : 0;
    touching += library.state == b2TOIOutput::e_touching ? 1 : 0;
  }
  EXPECT_GT(touching, 500);  // some 4% of the sweeps touch
  EXPECT_GT(sure, not_touching / 2);
}

// Both bodies moving: no shortcut (the library decides).
TEST(Box2dToi, TwoMovingBodiesAreLeftToTheLibrary) {
  b2CircleShape a, b;
  a.m_radius = b.m_radius = 0.1f;
  b2TOIInput input;
  input.proxyA.Set(&a, 0);
  input.proxyB.Set(&b, 0);
  input.sweepA.localCenter.SetZero();
  input.sweepA.c0.Set(0.0f, 0.0f);
  input.sweepA.c.Set(0.01f, 0.0f);
  input.sweepA.a0 = input.sweepA.a = 0.0f;
  input.sweepA.alpha0 = 0.0f;
  input.sweepB = input.sweepA;
  input.sweepB.c0.Set(5.0f, 0.0f);
  input.sweepB.c.Set(5.01f, 0.0f);
  input.tMax = 1.0f;
  EXPECT_FALSE(surely_never_touching(input));
  input.sweepB.c = input.sweepB.c0;  // now B stands: far apart, surely never touching
  EXPECT_TRUE(surely_never_touching(input));
}

}  // namespace
}  // namespace mslsim::engine::testing
