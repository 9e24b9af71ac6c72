// Each Box2D override (engine/box2d_overrides/README.md) is reached from inside libbox2d's own
// b2World::Step: in a scene of robot housings that drive into and away from the barrier, a net,
// a post and each other, every override's call count grows during Step and nowhere else, and
// each one's shortcut both answers (decided) and leaves calls to the library's own work.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <box2d/box2d.h>

#include "engine/box2d_overrides/box2d_overrides.h"
#include "engine/box2d_overrides/fixture_boxes.h"
#include "engine/engine.h"
#include "engine/housing_halves.h"
#include "engine_test_support.h"

namespace mslsim::engine::testing {
namespace {

constexpr Box2dOverride kAll[kBox2dOverrides] = {
    Box2dOverride::TimerConstructor,      Box2dOverride::TimerReset,
    Box2dOverride::TimerGetMilliseconds,  Box2dOverride::PolygonComputeAabb,
    Box2dOverride::FixtureSynchronize,    Box2dOverride::BodySynchronizeFixtures,
    Box2dOverride::TimeOfImpact,          Box2dOverride::CollidePolygons,
    Box2dOverride::CollideEdgeAndPolygon,
};

// The overrides that can leave a call to the library (all but the timer and the polygon bounds).
bool has_shortcut(Box2dOverride k) {
  return k != Box2dOverride::TimerConstructor && k != Box2dOverride::TimerReset &&
         k != Box2dOverride::TimerGetMilliseconds && k != Box2dOverride::PolygonComputeAabb;
}

Box2dOverrideCounts minus(const Box2dOverrideCounts& a, const Box2dOverrideCounts& b) {
  Box2dOverrideCounts d;
  for (int k = 0; k < kBox2dOverrides; ++k)
    d[k] = {a[k].calls - b[k].calls, a[k].decided - b[k].decided};
  return d;
}

// Counts of this thread's override calls made inside `step` only, summed over `steps` calls of it,
// with `between` (setting velocities) run before each; fails if `between` reaches an override.
template <class Step, class Between>
Box2dOverrideCounts calls_inside(int steps, Step&& step, Between&& between) {
  Box2dOverrideCounts inside{};
  for (int n = 0; n < steps; ++n) {
    const Box2dOverrideCounts before_between = box2d_override_calls();
    between(n);
    const Box2dOverrideCounts before = box2d_override_calls();
    for (int k = 0; k < kBox2dOverrides; ++k)
      EXPECT_EQ(before[k].calls, before_between[k].calls)
          << box2d_override_name(kAll[k]) << " outside Step";
    step();
    const Box2dOverrideCounts d = minus(box2d_override_calls(), before);
    for (int k = 0; k < kBox2dOverrides; ++k) {
      inside[k].calls += d[k].calls;
      inside[k].decided += d[k].decided;
    }
  }
  return inside;
}

// Every override was called; each shortcut both answered and left calls to the library.
void expect_each_reached(const Box2dOverrideCounts& c, int steps) {
  for (Box2dOverride k : kAll) {
    const Box2dOverrideCalls& n = c[static_cast<int>(k)];
    const std::string name(box2d_override_name(k));
    EXPECT_GT(n.calls, 0u) << name;
    if (has_shortcut(k)) {
      EXPECT_GT(n.decided, 0u) << name << ": its shortcut never answered";
      EXPECT_LT(n.decided, n.calls) << name << ": never left to the library";
    } else {
      EXPECT_EQ(n.decided, 0u) << name;
    }
  }
  // Step times itself (a b2Timer, read at its end) every time.
  EXPECT_GE(c[static_cast<int>(Box2dOverride::TimerConstructor)].calls,
            static_cast<std::uint64_t>(steps));
  EXPECT_GE(c[static_cast<int>(Box2dOverride::TimerGetMilliseconds)].calls,
            static_cast<std::uint64_t>(steps));
}

b2Vec2 v2(double x, double y) { return {static_cast<float>(x), static_cast<float>(y)}; }

// A robot as the engine builds it: the housing's two convex halves.
b2Body* add_housing(b2World& world, b2Vec2 at, FixtureBoxMemo* memo) {
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position = at;
  if (memo != nullptr) def.userData.pointer = reinterpret_cast<std::uintptr_t>(memo);
  b2Body* body = world.CreateBody(&def);
  for (const b2PolygonShape& half : housing_halves()) body->CreateFixture(&half, 100.0f);
  return body;
}

TEST(Box2dOverrides, EachIsReachedFromInsideTheLibrarysStep) {
  ASSERT_TRUE(box2d_overrides_built());
  b2World world(b2Vec2(0.0f, 0.0f));
  world.SetAllowSleeping(false);
  // The field: a barrier (a chain loop, x in +-4, y in +-3), a post and a two-sided net.
  b2BodyDef fdef;
  b2Body* field = world.CreateBody(&fdef);
  const b2Vec2 corners[4] = {v2(-4, -3), v2(-4, 3), v2(4, 3), v2(4, -3)};
  b2ChainShape barrier;
  barrier.CreateLoop(corners, 4);
  field->CreateFixture(&barrier, 0.0f);
  b2CircleShape post;
  post.m_p = v2(0.0, 2.0);
  post.m_radius = 0.0625f;
  field->CreateFixture(&post, 0.0f);
  b2EdgeShape net;
  net.SetTwoSided(v2(-2.5, 2.5), v2(-1.0, 2.5));
  field->CreateFixture(&net, 0.0f);
  // Robots, each swinging (+-0.5 m) about a place a little short of what it then touches: the
  // barrier, the post, the net, and two of them each other; the last in the open, without a memo
  // (as the Box2D baseline's robots).
  struct Swing {
    b2Vec2 at, axis;
    double phase;
  };
  const std::vector<Swing> swings = {
      {v2(3.35, 0.0), v2(1, 0), 0.0},   {v2(0.0, 1.35), v2(0, 1), 1.0},
      {v2(-1.7, 1.9), v2(0, 1), 2.0},   {v2(-1.5, -1.0), v2(1, 0), 0.0},
      {v2(-0.5, -1.0), v2(-1, 0), 0.0}, {v2(1.5, -1.5), v2(1, 1), 0.5},
  };
  std::vector<FixtureBoxMemo> memos(swings.size());
  std::vector<b2Body*> robots;
  for (std::size_t i = 0; i < swings.size(); ++i)
    robots.push_back(add_housing(world, swings[i].at, i + 1 < swings.size() ? &memos[i] : nullptr));
  constexpr float kDt = 0.005f;
  constexpr int kSteps = 800;  // 4 s: two swings each way
  const Box2dOverrideCounts inside = calls_inside(
      kSteps, [&] { world.Step(kDt, 8, 3); },
      [&](int n) {
        const double t = static_cast<double>(kDt) * n;
        for (std::size_t i = 0; i < robots.size(); ++i) {
          const double speed =
              0.8 * std::cos(1.6 * t + swings[i].phase);  // +-0.5 m about the place
          robots[i]->SetLinearVelocity(static_cast<float>(speed) * swings[i].axis);
          robots[i]->SetAngularVelocity(
              static_cast<float>(0.5 * std::sin(0.7 * t + static_cast<double>(i))));
        }
      });
  expect_each_reached(inside, kSteps);
}

// The engine's own World reaches them too (through its b2World::Step): robots driving at the
// barrier, a goal post, a side net and each other.
TEST(Box2dOverrides, EachIsReachedFromTheEnginesStep) {
  ASSERT_TRUE(box2d_overrides_built());
  World w(quiet_params(), 3);
  clear_robots(w);
  const FieldGeometry& f = w.field();
  const double post_x = 0.5 * f.goal_width + f.goal_post_radius;
  struct Drive {
    Team team;
    int id;
    Pose at;
  };
  // Facing +x: the command's vx is along the global x.
  const std::vector<Drive> drives = {
      {Team::Home, 1, {f.half_width() + f.border - 0.65, 0.0, 0.0}},
      {Team::Home, 2, {post_x - 0.65, f.half_length() - 0.5 * f.line_width, 0.0}},
      {Team::Home, 3, {-post_x - 0.65, f.half_length() + 0.5 * f.goal_depth, 0.0}},
      {Team::Away, 1, {-3.0, 0.0, 0.0}},
      {Team::Away, 2, {-2.0, 0.0, kPi}},
  };
  for (const Drive& d : drives) add_robot(w, d.team, d.id, d.at);
  constexpr int kSteps = 800;
  const Box2dOverrideCounts inside = calls_inside(
      kSteps, [&] { w.step(); },
      [&](int n) {
        const double t = w.params().dt * n;
        for (const Drive& d : drives) {
          DriveCommand c;
          c.vx = 0.8 * std::cos(1.6 * t);  // forward and back, +-0.5 m
          w.command(d.team, d.id, c);
        }
      });
  expect_each_reached(inside, kSteps);
}

}  // namespace
}  // namespace mslsim::engine::testing
