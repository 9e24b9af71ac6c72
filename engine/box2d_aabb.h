// b2PolygonShape::ComputeAABB overridden (box2d_aabb.cpp), as b2Timer is (box2d_timer.h): Box2D
// calls it twice per fixture of every moving body on every step (b2Fixture::Synchronize), some
// 7% of a corner batch's instructions. The override computes the same floats, both coordinates
// of a vertex in one SSE register: each lane does the library's operations in its order
// (b2Mul's products, difference and sum, then b2Min / b2Max, which are minps / maxps exactly),
// so every bound is the library's, bit for bit.
//
// b2Fixture::Synchronize is overridden there too: it computes a polygon's two boxes without the
// virtual call, and calls the broad phase's MoveProxy only when the tree would move the proxy
// (broad_phase_keeps is b2DynamicTree::MoveProxy's own first test, which returns false before
// it changes anything): some 2% of a corner batch's instructions went to those calls.
//
// A body may keep its polygon fixtures' last boxes in a FixtureBoxMemo (its user data points to
// one; World's robots do): a step's start transform is the last step's end transform, bit for
// bit, so the start box is the one computed then (the same function of the same floats).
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

// The boxes of a body's (up to two) polygon fixtures at the transform each was last synchronised
// to. b2Fixture::Synchronize reuses one when the transform asked for has the very same bits.
struct FixtureBoxMemo {
  static constexpr std::uint64_t kMagic = 0x6D736C73696D4242ULL;  // checked before use
  static constexpr int kFixtures = 2;
  std::uint64_t magic = kMagic;
  const b2Fixture* fixture[kFixtures] = {nullptr, nullptr};
  b2Transform xf[kFixtures];
  b2AABB box[kFixtures];
  bool valid[kFixtures] = {false, false};
};

// Referenced by World and the Box2D baseline so that the override's object file is linked.
int box2d_aabb_override_linked();

}  // namespace mslsim::engine
