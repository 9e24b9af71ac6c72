// b2PolygonShape::ComputeAABB overridden (fixture_boxes.cpp), as b2Timer is (timer.cpp): Box2D
// calls it twice per fixture of every moving body on every step (b2Fixture::Synchronize; its
// share of a corner batch in README.md here). The override computes the same floats, both
// coordinates of a vertex in one SSE register: each lane does the library's operations in its order
// (b2Mul's products, difference and sum, then b2Min / b2Max, which are minps / maxps exactly),
// so every bound is the library's, bit for bit.
//
// b2Fixture::Synchronize is overridden there too: it computes a polygon's two boxes without the
// virtual call, and calls the broad phase's MoveProxy only when the tree would move the proxy
// (broad_phase_keeps is b2DynamicTree::MoveProxy's own first test, which returns false before
// it changes anything).
//
// A body may keep its polygon fixtures' last boxes in a FixtureBoxMemo (its user data points to
// one; World's robots do): a step's start transform is the last step's end transform, bit for
// bit, so the start box is the one computed then (the same function of the same floats).
// With a memo, a step whose boxes surely stay inside the tree's fat boxes (surely_kept: a bound
// of how far the memo's boxes can have moved since) computes no box at all: the tree would keep
// the proxies, so nothing the simulation uses changes. Only b2Fixture::GetAABB then reads the
// box of the last tree test (stale, as Box2D's manual says it may be).
//
// That test is made per body in b2Body::SynchronizeFixtures, overridden too for a body with a
// memo (both housing halves at once, their boxes kept at one transform). Its start transform is
// the library's function of the sweep's start (c0, a0) and local centre, and the last step's
// end transform was that function of the same three (SynchronizeTransform, just before every
// awake SynchronizeFixtures): with the same bits it is taken from the memo instead of being
// computed again (a sincosf and a rotation per robot and step).
#pragma once

#include <cstdint>

#include <box2d/b2_collision.h>
#include <box2d/b2_math.h>

class b2Fixture;

namespace mslsim::engine {

// Box2D 2.4's test for a moved proxy (b2DynamicTree::MoveProxy): the tree's fat box `tree` still
// holds the swept box and is not more than four extensions larger than the fattened swept box
// (grown by b2_aabbExtension, stretched by b2_aabbMultiplier x displacement ahead).
bool broad_phase_keeps(const b2AABB& tree, const b2AABB& swept, const b2Vec2& displacement);

// A polygon's reach in its own frame: the largest |x| and |y| of its vertices.
struct PolygonReach {
  float x = 0.0f;
  float y = 0.0f;
};

// How far each bound of a polygon's box at some transform (`ref_box`) may move, per axis, with
// the tree's fat box `tree` still holding the swept box and no more than the four extensions too
// large (broad_phase_keeps), less a float-rounding margin; negative when it may not move at all.
struct BoxSlack {
  float x = -1.0f;
  float y = -1.0f;
};
BoxSlack keep_slack(const b2AABB& tree, const b2AABB& ref_box, PolygonReach reach, float radius);

// How far a bound of a polygon's box can move from transform `ref` to `xf`, per axis: a vertex
// moves at most |dc| |vx| + |ds| |vy| + |dpx| in x (and |ds| |vx| + |dc| |vy| + |dpy| in y).
b2Vec2 box_shift(const b2Transform& ref, const b2Transform& xf, PolygonReach reach);

// True only if the tree keeps the proxy of a polygon whose box at `ref` is `ref_box` after it
// moved to the swept box of its boxes at xf1 and xf2 (both shifts within the slack). False
// says nothing: the exact test must decide.
bool surely_kept(const b2AABB& tree, const b2AABB& ref_box, const b2Transform& ref,
                 PolygonReach reach, float radius, const b2Transform& xf1, const b2Transform& xf2);

// The boxes of a body's (up to two) polygon fixtures, each at the transform it was last computed
// for (and the polygon's reach, taken when the fixture claims its slot: a fixture's shape does
// not change). b2Fixture::Synchronize reuses a box when the transform asked for has the very
// same bits; b2Body::SynchronizeFixtures bounds the boxes from them as surely_kept does, with
// each slack kept for the tree box it was found for (that box changes only when its proxy moves).
struct FixtureBoxMemo {
  static constexpr std::uint64_t kMagic = 0x6D736C73696D4242ULL;  // checked before use
  static constexpr int kFixtures = 2;
  std::uint64_t magic = kMagic;
  const b2Fixture* fixture[kFixtures] = {nullptr, nullptr};
  b2Transform xf[kFixtures];
  b2AABB box[kFixtures];
  PolygonReach reach[kFixtures];
  bool valid[kFixtures] = {false, false};
  b2AABB tree[kFixtures];  // the tree's fat box the slack was found for
  BoxSlack slack[kFixtures];
  bool slack_valid[kFixtures] = {false, false};
  // The body's sweep end at its last synchronisation (centre, angle, local centre) and the
  // transform Box2D made of them (b2Body::SynchronizeFixtures).
  struct SweepEnd {
    float cx, cy, a, lx, ly;
  } end{};
  b2Transform end_xf;
  bool end_valid = false;
};

}  // namespace mslsim::engine
