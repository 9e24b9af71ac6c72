// The b2PolygonShape::ComputeAABB override (engine/box2d_overrides/fixture_boxes.h) gives the
// library's bounds bit for bit: Box2D 2.4's definition, stated directly, over random polygons and
// transforms.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <vector>

#include <box2d/b2_body.h>
#include <box2d/b2_broad_phase.h>
#include <box2d/b2_collision.h>
#include <box2d/b2_contact_manager.h>
#include <box2d/b2_dynamic_tree.h>
#include <box2d/b2_math.h>
#include <box2d/b2_fixture.h>
#include <box2d/b2_polygon_shape.h>
#include <box2d/b2_world.h>

#include "engine/box2d_overrides/fixture_boxes.h"

namespace mslsim::engine::testing {
namespace {

// The bounds by their definition (Box2D 2.4, b2_polygon_shape.cpp), one float at a time: each
// vertex to the world with b2Mul, the running least and greatest kept as b2Min / b2Max keep them
// (a later equal value replaces the kept one), then the polygon's radius off and on.
b2AABB aabb_by_definition(const b2PolygonShape& s, const b2Transform& xf) {
  const b2Vec2 first = b2Mul(xf, s.m_vertices[0]);
  float lo_x = first.x, lo_y = first.y, hi_x = first.x, hi_y = first.y;
  for (int32 i = 1; i < s.m_count; ++i) {
    const b2Vec2 w = b2Mul(xf, s.m_vertices[i]);
    lo_x = lo_x < w.x ? lo_x : w.x;
    lo_y = lo_y < w.y ? lo_y : w.y;
    hi_x = hi_x > w.x ? hi_x : w.x;
    hi_y = hi_y > w.y ? hi_y : w.y;
  }
  b2AABB out;
  out.lowerBound.Set(lo_x - s.m_radius, lo_y - s.m_radius);
  out.upperBound.Set(hi_x + s.m_radius, hi_y + s.m_radius);
  return out;
}

std::uint32_t bits(float f) { return std::bit_cast<std::uint32_t>(f); }

TEST(Box2dAabb, PolygonBoundsAreTheLibrarysBitForBit) {
  std::mt19937_64 rng(20261217);
  std::uniform_real_distribution<float> coord(-0.4f, 0.4f), place(-12.0f, 12.0f),
      angle(-7.0f, 7.0f);
  for (int k = 0; k < 20000; ++k) {
    b2PolygonShape shape;
    if (k % 5 == 0) {
      shape.SetAsBox(0.1f + std::abs(coord(rng)), 0.1f + std::abs(coord(rng)));
    } else {
      b2Vec2 v[b2_maxPolygonVertices];
      const int n = 3 + k % (b2_maxPolygonVertices - 2);
      for (int i = 0; i < n; ++i) {
        const float a =
            6.2831853f * static_cast<float>(i) / static_cast<float>(n) + 0.3f * coord(rng);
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
    xf.Set(k % 7 == 0 ? b2Vec2(0.0f, -0.0f) : b2Vec2(place(rng), place(rng)),
           k % 11 == 0 ? 0.0f : angle(rng));
    b2AABB got;
    shape.ComputeAABB(&got, xf, 0);
    const b2AABB want = aabb_by_definition(shape, xf);
    ASSERT_EQ(bits(got.lowerBound.x), bits(want.lowerBound.x)) << k;
    ASSERT_EQ(bits(got.lowerBound.y), bits(want.lowerBound.y)) << k;
    ASSERT_EQ(bits(got.upperBound.x), bits(want.upperBound.x)) << k;
    ASSERT_EQ(bits(got.upperBound.y), bits(want.upperBound.y)) << k;
  }
}

// broad_phase_keeps is the tree's own test: over random boxes and motions, it holds exactly when
// the library's b2DynamicTree::MoveProxy leaves the proxy where it is (returns false).
TEST(Box2dAabb, BroadPhaseKeepsExactlyWhenTheTreeDoesNotMove) {
  std::mt19937_64 rng(20261218);
  std::uniform_real_distribution<float> place(-10.0f, 10.0f), size(0.05f, 0.6f), step(-0.3f, 0.3f);
  b2DynamicTree tree;
  b2AABB box;
  box.lowerBound.Set(0.0f, 0.0f);
  box.upperBound.Set(0.5f, 0.5f);
  const int32 id = tree.CreateProxy(box, nullptr);
  b2AABB other = box;  // a second proxy, so that the tree has inner nodes
  other.lowerBound.Set(3.0f, 3.0f);
  other.upperBound.Set(3.5f, 3.5f);
  tree.CreateProxy(other, nullptr);
  int kept = 0, moved = 0;
  for (int k = 0; k < 20000; ++k) {
    // Mostly small moves of the same box (kept), now and then a jump or a shrink (moved).
    if (k % 50 == 0) {
      const float x = place(rng), y = place(rng);
      box.lowerBound.Set(x, y);
      box.upperBound.Set(x + size(rng), y + size(rng));
    }
    const b2Vec2 d(k % 7 == 0 ? 0.0f : 0.05f * step(rng), k % 5 == 0 ? -0.0f : 0.05f * step(rng));
    box.lowerBound += d;
    box.upperBound += d;
    if (k % 97 == 0) box.upperBound = box.lowerBound + b2Vec2(0.01f, 0.01f);  // much smaller
    const bool keeps = broad_phase_keeps(tree.GetFatAABB(id), box, d);
    const bool tree_moved = tree.MoveProxy(id, box, d);
    ASSERT_EQ(keeps, !tree_moved) << k;
    kept += keeps ? 1 : 0;
    moved += tree_moved ? 1 : 0;
  }
  EXPECT_GT(kept, 5000);
  EXPECT_GT(moved, 500);
}

// surely_kept is never wrong: over random polygons, fat boxes (some stretched by a fast move)
// and transforms near the memo's, whenever it holds the library's b2DynamicTree::MoveProxy,
// given the exact swept box and displacement, leaves the proxy where it is; and it holds often.
TEST(Box2dAabb, SurelyKeptOnlyWhenTheTreeKeeps) {
  std::mt19937_64 rng(20261220);
  std::uniform_real_distribution<float> coord(-0.4f, 0.4f), place(-12.0f, 12.0f),
      angle(-7.0f, 7.0f);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  const auto box_at = [](const b2PolygonShape& s, const b2Transform& xf) {
    b2AABB b;
    s.ComputeAABB(&b, xf, 0);
    return b;
  };
  const auto near = [&](const b2Transform& from, float reach) {
    b2Transform xf;
    xf.Set(from.p + reach * b2Vec2(unit(rng), unit(rng)),
           from.q.GetAngle() + 2.0f * reach * unit(rng));
    return xf;
  };
  int sure = 0, kept = 0, huge = 0;
  for (int k = 0; k < 20000; ++k) {
    b2PolygonShape shape;
    b2Vec2 v[b2_maxPolygonVertices];
    const int n = 3 + k % (b2_maxPolygonVertices - 2);
    for (int i = 0; i < n; ++i) {
      const float a =
          6.2831853f * static_cast<float>(i) / static_cast<float>(n) + 0.3f * coord(rng);
      const float r = 0.05f + std::abs(coord(rng));
      v[i].Set(0.1f * coord(rng) + r * std::cos(a), r * std::sin(a));
    }
    shape.Set(v, n);
    if (k % 13 == 0) shape.m_radius = 0.0f;
    PolygonReach reach;
    for (int i = 0; i < shape.m_count; ++i) {
      reach.x = std::max(reach.x, std::abs(shape.m_vertices[i].x));
      reach.y = std::max(reach.y, std::abs(shape.m_vertices[i].y));
    }
    // The tree's box: made at xf0, now and then moved on with a (fast) predicted motion.
    b2Transform xf0;
    xf0.Set(k % 7 == 0 ? b2Vec2(0.0f, -0.0f) : b2Vec2(place(rng), place(rng)),
            k % 11 == 0 ? 0.0f : angle(rng));
    b2DynamicTree tree;
    const int32 id = tree.CreateProxy(box_at(shape, xf0), nullptr);
    if (k % 3 == 0) {
      const b2Transform xm = near(xf0, 0.3f);
      const b2Vec2 d = (k % 2 == 0 ? 0.5f : 0.02f) * b2Vec2(unit(rng), unit(rng));
      tree.MoveProxy(id, box_at(shape, xm), d);
      xf0 = xm;
    }
    // The memo's transform and box, and this step's two transforms, near the tree's: at scales
    // from far inside the fat box to well beyond it.
    const float scale = k % 4 == 0 ? 0.003f : k % 4 == 1 ? 0.03f : k % 4 == 2 ? 0.08f : 0.3f;
    const b2Transform ref = k % 5 == 0 ? xf0 : near(xf0, scale);
    const b2Transform xf1 = k % 6 == 0 ? ref : near(ref, scale);
    const b2Transform xf2 = k % 8 == 0 ? xf1 : near(xf1, scale);
    const b2AABB fat = tree.GetFatAABB(id);
    const bool surely = surely_kept(fat, box_at(shape, ref), ref, reach, shape.m_radius, xf1, xf2);
    const b2AABB at1 = box_at(shape, xf1), at2 = box_at(shape, xf2);
    b2AABB swept;
    swept.Combine(at1, at2);
    const b2Vec2 displacement = at2.GetCenter() - at1.GetCenter();
    const bool library_keeps = !tree.MoveProxy(id, swept, displacement);
    if (surely) {
      ASSERT_TRUE(library_keeps) << k;
    }
    sure += surely ? 1 : 0;
    kept += library_keeps ? 1 : 0;
    huge += !library_keeps && fat.Contains(swept) ? 1 : 0;  // moved only because too large
  }
  EXPECT_GT(huge, 100);
  EXPECT_GT(kept, 8000);
  EXPECT_GT(sure, kept / 2);
}

// The SynchronizeFixtures override's own start transform (when the memo has none) is the
// library's: Box2D's SynchronizeTransform leaves each body at q.Set(a), c - b2Mul(q, localCenter)
// of its sweep, and the same expression here gives those bits, for bodies whose centre of mass
// is off their origin, over random pushes and spins.
TEST(Box2dAabb, StartTransformIsTheLibrarysBitForBit) {
  b2World world(b2Vec2(0.0f, 0.0f));
  std::vector<b2Body*> bodies;
  for (int i = 0; i < 6; ++i) {
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.position.Set(-6.0f + 2.1f * static_cast<float>(i), 0.5f * static_cast<float>(i % 3));
    b2Body* b = world.CreateBody(&def);
    b2PolygonShape box;
    box.SetAsBox(0.2f, 0.15f,
                 b2Vec2(0.05f * static_cast<float>(i + 1), -0.03f * static_cast<float>(i)), 0.3f);
    b->CreateFixture(&box, 1.0f);
    bodies.push_back(b);
  }
  std::mt19937_64 rng(20261221);
  std::uniform_real_distribution<float> speed(-3.0f, 3.0f), spin(-9.0f, 9.0f);
  for (int k = 0; k < 3000; ++k) {
    for (b2Body* b : bodies) {
      b->SetLinearVelocity(b2Vec2(speed(rng), speed(rng)));
      b->SetAngularVelocity(spin(rng));
    }
    world.Step(0.005f, 8, 3);
    for (const b2Body* b : bodies) {
      b2Transform mine;
      mine.q.Set(b->GetAngle());
      mine.p = b->GetWorldCenter() - b2Mul(mine.q, b->GetLocalCenter());
      const b2Transform& library = b->GetTransform();
      ASSERT_EQ(bits(mine.p.x), bits(library.p.x)) << k;
      ASSERT_EQ(bits(mine.p.y), bits(library.p.y)) << k;
      ASSERT_EQ(bits(mine.q.s), bits(library.q.s)) << k;
      ASSERT_EQ(bits(mine.q.c), bits(library.q.c)) << k;
    }
  }
}

// The tree's fat box of every fixture proxy in a world (what its collisions are found from).
std::map<const b2Fixture*, b2AABB> fat_boxes(const b2World& world) {
  struct Collect {
    const b2BroadPhase* broad_phase;
    std::map<const b2Fixture*, b2AABB> boxes;
    bool QueryCallback(int32 proxy_id) {
      const auto* proxy = static_cast<const b2FixtureProxy*>(broad_phase->GetUserData(proxy_id));
      boxes[proxy->fixture] = broad_phase->GetFatAABB(proxy_id);
      return true;
    }
  };
  const b2BroadPhase& broad_phase = world.GetContactManager().m_broadPhase;
  Collect all{&broad_phase, {}};
  b2AABB everywhere;
  everywhere.lowerBound.Set(-1e6f, -1e6f);
  everywhere.upperBound.Set(1e6f, 1e6f);
  broad_phase.Query(&all, everywhere);
  return all.boxes;
}

// Two worlds stepped alike, one whose bodies keep their boxes in a FixtureBoxMemo and one whose
// do not: every fixture's broad-phase (fat) box, every contact and every body's transform stay
// bit-equal, through pushes, collisions and teleports (SetTransform). The memo's fixtures skip
// most box computations (their GetAABB is then the last tree test's, which nothing reads).
TEST(Box2dAabb, BoxesKeptInAMemoChangeNothing) {
  struct Twin {
    b2World world{b2Vec2(0.0f, 0.0f)};
    std::vector<b2Body*> bodies;
  };
  std::vector<FixtureBoxMemo> memos(6);
  Twin with, without;
  for (Twin* t : {&with, &without}) {
    b2BodyDef wall;
    b2Body* field = t->world.CreateBody(&wall);
    b2PolygonShape box;
    box.SetAsBox(0.2f, 5.0f, b2Vec2(5.2f, 0.0f), 0.0f);
    field->CreateFixture(&box, 0.0f);
    for (int i = 0; i < 6; ++i) {
      b2BodyDef def;
      def.type = b2_dynamicBody;
      def.position.Set(-3.0f + 1.1f * static_cast<float>(i), 0.3f * static_cast<float>(i % 2));
      if (t == &with)
        def.userData.pointer =
            reinterpret_cast<std::uintptr_t>(&memos[static_cast<std::size_t>(i)]);
      b2Body* b = t->world.CreateBody(&def);
      for (float side : {1.0f, -1.0f}) {
        b2Vec2 v[4] = {{0.0f, 0.0f}, {0.25f, 0.0f}, {0.2f, side * 0.2f}, {0.0f, side * 0.25f}};
        b2PolygonShape half;
        half.Set(v, 4);
        b->CreateFixture(&half, 1.0f);
      }
      t->bodies.push_back(b);
    }
  }
  std::mt19937_64 rng(20261219);
  std::uniform_real_distribution<float> speed(-3.0f, 3.0f), spin(-4.0f, 4.0f), place(-4.0f, 4.0f);
  int reused = 0, skipped = 0;
  // Fixtures whose GetAABB differs from the twin's: the memo skipped computing their boxes.
  const auto stale_boxes = [](const std::vector<b2Body*>& a, const std::vector<b2Body*>& b) {
    int n = 0;
    for (std::size_t j = 0; j < a.size(); ++j)
      for (const b2Fixture *fa = a[j]->GetFixtureList(), *fb = b[j]->GetFixtureList(); fa && fb;
           fa = fa->GetNext(), fb = fb->GetNext())
        n += bits(fa->GetAABB(0).upperBound.x) != bits(fb->GetAABB(0).upperBound.x) ? 1 : 0;
    return n;
  };
  for (int k = 0; k < 2000; ++k) {
    const std::size_t i = static_cast<std::size_t>(k % 6);
    const b2Vec2 v(speed(rng), speed(rng));
    const float w = spin(rng);
    const bool teleport = k % 97 == 0;
    const b2Vec2 to(place(rng), place(rng));
    for (Twin* t : {&with, &without}) {
      t->bodies[i]->SetLinearVelocity(v);
      t->bodies[i]->SetAngularVelocity(w);
      if (teleport) t->bodies[i]->SetTransform(to, w);
      t->world.Step(0.005f, 8, 3);
    }
    for (std::size_t j = 0; j < 6; ++j) {
      const b2Transform& a = with.bodies[j]->GetTransform();
      const b2Transform& b = without.bodies[j]->GetTransform();
      ASSERT_EQ(bits(a.p.x), bits(b.p.x)) << k;
      ASSERT_EQ(bits(a.q.s), bits(b.q.s)) << k;
      ASSERT_EQ(bits(a.p.y), bits(b.p.y)) << k;
      ASSERT_EQ(bits(a.q.c), bits(b.q.c)) << k;
      const b2Fixture* fa = with.bodies[j]->GetFixtureList();
      const b2Fixture* fb = without.bodies[j]->GetFixtureList();
      const auto boxes_a = fat_boxes(with.world), boxes_b = fat_boxes(without.world);
      for (; fa != nullptr && fb != nullptr; fa = fa->GetNext(), fb = fb->GetNext()) {
        const b2AABB& ba = boxes_a.at(fa);
        const b2AABB& bb = boxes_b.at(fb);
        ASSERT_EQ(bits(ba.lowerBound.x), bits(bb.lowerBound.x)) << k;
        ASSERT_EQ(bits(ba.lowerBound.y), bits(bb.lowerBound.y)) << k;
        ASSERT_EQ(bits(ba.upperBound.x), bits(bb.upperBound.x)) << k;
        ASSERT_EQ(bits(ba.upperBound.y), bits(bb.upperBound.y)) << k;
      }
    }
    ASSERT_EQ(with.world.GetContactCount(), without.world.GetContactCount()) << k;
    skipped += stale_boxes(with.bodies, without.bodies);
  }
  for (const FixtureBoxMemo& m : memos) reused += m.valid[0] && m.valid[1] && m.end_valid ? 1 : 0;
  EXPECT_EQ(reused, 6);      // every body's two fixtures and its start transform used their memo
  EXPECT_GT(skipped, 2000);  // and often computed no box at all
}

}  // namespace
}  // namespace mslsim::engine::testing
