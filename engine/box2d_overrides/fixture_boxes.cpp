// b2PolygonShape::ComputeAABB overridden (see fixture_boxes.h). Box2D 2.4's definition
// (b2_polygon_shape.cpp):
//   lower = upper = b2Mul(xf, v[0]); for each further vertex v = b2Mul(xf, v[i]):
//   lower = b2Min(lower, v), upper = b2Max(upper, v); then lower - r, upper + r (r = m_radius),
// with b2Mul(xf, v) = ((c vx - s vy) + px, (s vx + c vy) + py) and b2Min(a, b) = a < b ? a : b.
#include "engine/box2d_overrides/fixture_boxes.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstring>

#include <box2d/b2_body.h>
#include <box2d/b2_broad_phase.h>
#include <box2d/b2_collision.h>
#include <box2d/b2_fixture.h>
#include <box2d/b2_polygon_shape.h>
#include <box2d/b2_world.h>

#include "engine/box2d_overrides/internal.h"

namespace mslsim::engine {

namespace {
// This thread's calls of each override, and those it answered itself (internal.h).
thread_local constinit Box2dOverrideCalls aabb_calls{}, fixture_calls{}, body_calls{};
}  // namespace

namespace box2d_overrides {
void read_fixture_boxes_calls(Box2dOverrideCounts& out) {
  out[static_cast<int>(Box2dOverride::PolygonComputeAabb)] = aabb_calls;
  out[static_cast<int>(Box2dOverride::FixtureSynchronize)] = fixture_calls;
  out[static_cast<int>(Box2dOverride::BodySynchronizeFixtures)] = body_calls;
}
}  // namespace box2d_overrides

bool broad_phase_keeps(const b2AABB& tree, const b2AABB& swept, const b2Vec2& displacement) {
  // The fattened box: the swept one grown by the extension, and stretched by the predicted
  // motion (the multiplier times the displacement) on the side it moves to.
  const b2Vec2 grow(b2_aabbExtension, b2_aabbExtension);
  b2Vec2 lo = swept.lowerBound - grow;
  b2Vec2 hi = swept.upperBound + grow;
  const b2Vec2 ahead = b2_aabbMultiplier * displacement;
  if (ahead.x < 0.0f)
    lo.x += ahead.x;
  else
    hi.x += ahead.x;
  if (ahead.y < 0.0f)
    lo.y += ahead.y;
  else
    hi.y += ahead.y;
  // Kept while the tree's box still holds the swept one and is no larger than the fattened box
  // grown by four more extensions.
  if (!tree.Contains(swept)) return false;
  b2AABB limit;
  limit.lowerBound = lo - 4.0f * grow;
  limit.upperBound = hi + 4.0f * grow;
  return limit.Contains(tree);
}

BoxSlack keep_slack(const b2AABB& tree, const b2AABB& ref_box, PolygonReach reach, float radius) {
  // Float rounding: a box bound is a few roundings (2^-24 relative each) of numbers no larger
  // than `size` (while the tree's box holds the boxes: Box2D's rotations are sin / cos, so
  // |p| <= |bound| + the reach), and the tree's test, the slack and the shifts round a few times
  // more: 1e-5 relative is some ten times all of it.
  const float size = std::max(std::max(std::abs(tree.lowerBound.x), std::abs(tree.lowerBound.y)),
                              std::max(std::abs(tree.upperBound.x), std::abs(tree.upperBound.y))) +
                     2.0f * (reach.x + reach.y) + std::abs(radius);
  const float margin = 1e-5f * (1.0f + size);
  // Each bound moved by at most d (and the margin): the tree's box still holds the swept box
  // while d <= the room to its edge, and is not too large while d <= its excess over the
  // nearest fattened bound less the five extensions (the predicted-motion stretch only enlarges
  // the fattened box, so leaving it out is safe; the float sum 0.5 is below the extensions' real
  // 0.5000000075, on the safe side too).
  const float five = b2_aabbExtension + 4.0f * b2_aabbExtension;
  const auto axis = [&](float lo, float hi, float t_lo, float t_hi) {
    const float room = std::min(lo - t_lo, t_hi - hi);
    const float excess = std::min(t_lo - lo, hi - t_hi) + five - margin;
    return std::min(room, excess) - 2.0f * margin;
  };
  BoxSlack slack;
  slack.x = axis(ref_box.lowerBound.x, ref_box.upperBound.x, tree.lowerBound.x, tree.upperBound.x);
  slack.y = axis(ref_box.lowerBound.y, ref_box.upperBound.y, tree.lowerBound.y, tree.upperBound.y);
  return slack;
}

b2Vec2 box_shift(const b2Transform& ref, const b2Transform& xf, PolygonReach reach) {
  const float dc = std::abs(xf.q.c - ref.q.c), ds = std::abs(xf.q.s - ref.q.s);
  return {dc * reach.x + ds * reach.y + std::abs(xf.p.x - ref.p.x),
          ds * reach.x + dc * reach.y + std::abs(xf.p.y - ref.p.y)};
}

bool surely_kept(const b2AABB& tree, const b2AABB& ref_box, const b2Transform& ref,
                 PolygonReach reach, float radius, const b2Transform& xf1, const b2Transform& xf2) {
  const BoxSlack slack = keep_slack(tree, ref_box, reach, radius);
  const b2Vec2 d1 = box_shift(ref, xf1, reach), d2 = box_shift(ref, xf2, reach);
  return d1.x <= slack.x && d1.y <= slack.y && d2.x <= slack.x && d2.y <= slack.y;
}

}  // namespace mslsim::engine

namespace {

// The same 16 bytes: the same floats, signed zeros and all (a box is a function of them).
bool same_bits(const b2Transform& a, const b2Transform& b) {
  return std::memcmp(&a, &b, sizeof(b2Transform)) == 0;
}
bool same_bits(const b2AABB& a, const b2AABB& b) {
  return std::memcmp(&a, &b, sizeof(b2AABB)) == 0;
}

// The slack of a memo's fixture k in the tree's box `tree` (found again only when that box has
// changed: it moves only with its proxy).
mslsim::engine::BoxSlack memo_slack(mslsim::engine::FixtureBoxMemo& memo, int k, const b2AABB& tree,
                                    float radius) {
  if (!memo.slack_valid[k] || !same_bits(memo.tree[k], tree)) {
    memo.tree[k] = tree;
    memo.slack[k] = mslsim::engine::keep_slack(tree, memo.box[k], memo.reach[k], radius);
    memo.slack_valid[k] = true;
  }
  return memo.slack[k];
}

// The memo's slot of fixture f (claimed on its first synchronisation, with its polygon's
// reach), or -1 when it is full.
int memo_slot(mslsim::engine::FixtureBoxMemo& memo, const b2Fixture* f,
              const b2PolygonShape& polygon) {
  for (int k = 0; k < mslsim::engine::FixtureBoxMemo::kFixtures; ++k) {
    if (memo.fixture[k] == f) return k;
    if (memo.fixture[k] == nullptr) {
      memo.fixture[k] = f;
      mslsim::engine::PolygonReach reach;
      for (int32 i = 0; i < polygon.m_count; ++i) {
        reach.x = std::max(reach.x, std::abs(polygon.m_vertices[i].x));
        reach.y = std::max(reach.y, std::abs(polygon.m_vertices[i].y));
      }
      memo.reach[k] = reach;
      return k;
    }
  }
  return -1;
}

}  // namespace

#if defined(__SSE2__)  // elsewhere the library's own definition stays
void b2PolygonShape::ComputeAABB(b2AABB* aabb, const b2Transform& xf, int32 childIndex) const {
  B2_NOT_USED(childIndex);
  ++mslsim::engine::aabb_calls.calls;  // no shortcut: always the library's bounds, computed here
  // Lanes (x, y, -, -): x = (c vx) - (s vy) + px and y = (s vx) - ((-c) vy) + py, the library's
  // operations in its order (a - ((-c) b) is a + c b exactly: negation is exact and commutes
  // with the rounding). minps / maxps are b2Min / b2Max exactly (a < b ? a : b, a > b ? a : b),
  // taken in the library's order too (which of two equal zeros is kept depends on it).
  const __m128 cs = _mm_setr_ps(xf.q.c, xf.q.s, 0.0f, 0.0f);
  const __m128 sn = _mm_setr_ps(xf.q.s, -xf.q.c, 0.0f, 0.0f);
  const __m128 p = _mm_setr_ps(xf.p.x, xf.p.y, 0.0f, 0.0f);
  const auto world = [&](const b2Vec2& v) {
    return _mm_add_ps(
        _mm_sub_ps(_mm_mul_ps(cs, _mm_set1_ps(v.x)), _mm_mul_ps(sn, _mm_set1_ps(v.y))), p);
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
#endif

void b2Fixture::Synchronize(b2BroadPhase* broadPhase, const b2Transform& xf1,
                            const b2Transform& xf2) {
  // Each proxy's box covers the shape at both transforms; the tree moves it only when the new
  // box leaves its fattened one (broad_phase_keeps, the tree's own first test): otherwise the
  // library's MoveProxy returns at once and changes nothing, so it is not called. A polygon's
  // boxes come from the override above directly (no virtual call); a memo's box is reused for
  // the same transform, and the memo keeps the end box (b2Body::SynchronizeFixtures below
  // bounds the next steps' boxes from it).
  const b2PolygonShape* polygon = m_shape->GetType() == b2Shape::e_polygon
                                      ? static_cast<const b2PolygonShape*>(m_shape)
                                      : nullptr;
  auto* memo = reinterpret_cast<mslsim::engine::FixtureBoxMemo*>(m_body->GetUserData().pointer);
  if (memo != nullptr && memo->magic != mslsim::engine::FixtureBoxMemo::kMagic) memo = nullptr;
  ++mslsim::engine::fixture_calls.calls;
  bool moved = false;
  for (int32 i = 0; i < m_proxyCount; ++i) {
    b2FixtureProxy& proxy = m_proxies[i];
    b2AABB at1, at2;
    if (polygon != nullptr) {
      const int k = memo != nullptr && m_proxyCount == 1 ? memo_slot(*memo, this, *polygon) : -1;
      if (k >= 0 && memo->valid[k] && same_bits(memo->xf[k], xf1)) {
        at1 = memo->box[k];
      } else {
        polygon->b2PolygonShape::ComputeAABB(&at1, xf1, proxy.childIndex);
      }
      if (same_bits(xf2, xf1)) {
        at2 = at1;
      } else {
        polygon->b2PolygonShape::ComputeAABB(&at2, xf2, proxy.childIndex);
      }
      if (k >= 0) {
        memo->xf[k] = xf2;
        memo->box[k] = at2;
        memo->valid[k] = true;
        memo->slack_valid[k] = false;  // a new box: its slack is found when next asked
      }
    } else {
      m_shape->ComputeAABB(&at1, xf1, proxy.childIndex);
      m_shape->ComputeAABB(&at2, xf2, proxy.childIndex);
    }
    proxy.aabb.Combine(at1, at2);
    const b2Vec2 displacement = at2.GetCenter() - at1.GetCenter();
    if (mslsim::engine::broad_phase_keeps(broadPhase->GetFatAABB(proxy.proxyId), proxy.aabb,
                                          displacement))
      continue;
    broadPhase->MoveProxy(proxy.proxyId, proxy.aabb, displacement);
    moved = true;
  }
  if (!moved) ++mslsim::engine::fixture_calls.decided;
}

void b2Body::SynchronizeFixtures() {
  // Box2D 2.4.1's own (b2_body.cpp), but an awake body with a memo takes its start transform from
  // the memo when the sweep starts where the last one ended, bit for bit: that transform is the
  // same function (q.Set(a), c - b2Mul(q, localCenter)) of the same floats.
  ++mslsim::engine::body_calls.calls;
  b2BroadPhase* broadPhase = &m_world->m_contactManager.m_broadPhase;
  if ((m_flags & b2Body::e_awakeFlag) == 0) {
    for (b2Fixture* f = m_fixtureList; f != nullptr; f = f->m_next)
      f->Synchronize(broadPhase, m_xf, m_xf);
    return;
  }
  auto* memo = reinterpret_cast<mslsim::engine::FixtureBoxMemo*>(m_userData.pointer);
  if (memo != nullptr && memo->magic != mslsim::engine::FixtureBoxMemo::kMagic) memo = nullptr;
  using SweepEnd = mslsim::engine::FixtureBoxMemo::SweepEnd;
  const SweepEnd start{m_sweep.c0.x, m_sweep.c0.y, m_sweep.a0, m_sweep.localCenter.x,
                       m_sweep.localCenter.y};
  b2Transform xf1;
  if (memo != nullptr && memo->end_valid &&
      std::memcmp(&start, &memo->end, sizeof(SweepEnd)) == 0) {
    xf1 = memo->end_xf;
  } else {
    xf1.q.Set(m_sweep.a0);
    xf1.p = m_sweep.c0 - b2Mul(xf1.q, m_sweep.localCenter);
  }
  if (memo != nullptr) {
    // Every awake call comes right after SynchronizeTransform (b2World::Solve, SolveTOI): m_xf
    // is the function of the sweep's end as it stands.
    memo->end = {m_sweep.c.x, m_sweep.c.y, m_sweep.a, m_sweep.localCenter.x, m_sweep.localCenter.y};
    memo->end_xf = m_xf;
    memo->end_valid = true;
    // Both housing halves with boxes at one transform (the memo's fixtures, in the body's order):
    // when the tree surely keeps both proxies (each box shifts no farther than its slack,
    // surely_kept), the library's Synchronize calls would change nothing the simulation reads
    // (only each proxy.aabb, which GetAABB alone reads): none is made.
    bool kept = memo->valid[0] && memo->valid[1] &&
                std::memcmp(&memo->xf[0], &memo->xf[1], sizeof(b2Transform)) == 0;
    const b2Fixture* f = m_fixtureList;
    for (int k = 0; kept && k < mslsim::engine::FixtureBoxMemo::kFixtures; ++k, f = f->m_next)
      kept = f != nullptr && memo->fixture[k] == f && f->m_proxyCount == 1;
    if (kept && f == nullptr) {
      const mslsim::engine::PolygonReach reach{std::max(memo->reach[0].x, memo->reach[1].x),
                                               std::max(memo->reach[0].y, memo->reach[1].y)};
      const b2Vec2 d1 = mslsim::engine::box_shift(memo->xf[0], xf1, reach);
      const b2Vec2 d2 = mslsim::engine::box_shift(memo->xf[0], m_xf, reach);
      const b2Vec2 d = b2Max(d1, d2);
      f = m_fixtureList;
      for (int k = 0; kept && k < mslsim::engine::FixtureBoxMemo::kFixtures; ++k, f = f->m_next) {
        const mslsim::engine::BoxSlack slack = memo_slack(
            *memo, k, broadPhase->GetFatAABB(f->m_proxies[0].proxyId), f->m_shape->m_radius);
        kept = d.x <= slack.x && d.y <= slack.y;
      }
      if (kept) {
        ++mslsim::engine::body_calls.decided;
        return;
      }
    }
  }
  // Otherwise the library's calls (each fixture's exact test; the memo's boxes all at m_xf after).
  for (b2Fixture* fx = m_fixtureList; fx != nullptr; fx = fx->m_next)
    fx->Synchronize(broadPhase, xf1, m_xf);
}
