// b2PolygonShape::ComputeAABB overridden (box2d_aabb.cpp), as b2Timer is (box2d_timer.h): Box2D
// calls it twice per fixture of every moving body on every step (b2Fixture::Synchronize), some
// 7% of a corner batch's instructions. The override computes the same floats, both coordinates
// of a vertex in one SSE register: each lane does the library's operations in its order
// (b2Mul's products, difference and sum, then b2Min / b2Max, which are minps / maxps exactly),
// so every bound is the library's, bit for bit.
#pragma once

namespace mslsim::engine {

// Referenced by World and the Box2D baseline so that the override's object file is linked.
int box2d_aabb_override_linked();

}  // namespace mslsim::engine
