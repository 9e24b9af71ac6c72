// b2TimeOfImpact overridden (see time_of_impact.h). Box2D 2.4.1 answers e_touching only when the
// distance of the two core shapes (b2Distance without radii) at some time t1 of the sweep is
// below target + tolerance (target = max(linearSlop, rA + rB - 3 linearSlop), tolerance =
// linearSlop / 4); SolveTOI gives every other answer alpha 1.
#include "engine/box2d_overrides/time_of_impact.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <box2d/b2_common.h>

#include "engine/box2d_overrides/internal.h"
#include "engine/box2d_overrides/library_definition.h"

// libbox2d's call counter (b2_time_of_impact.cpp), kept counting every call.
B2_API extern int32 b2_toiCalls;

namespace mslsim::engine {

namespace {
// This thread's calls of the override, and those it answered itself (internal.h).
thread_local constinit Box2dOverrideCalls toi_calls{};
}  // namespace

namespace box2d_overrides {
void read_time_of_impact_calls(Box2dOverrideCounts& out) {
  out[static_cast<int>(Box2dOverride::TimeOfImpact)] = toi_calls;
}
}  // namespace box2d_overrides

namespace {

using TimeOfImpact = void (*)(b2TOIOutput*, const b2TOIInput*);

// The same centre and angle at both ends of the sweep (bit for bit): the body stands.
bool stands(const b2Sweep& s) {
  return std::memcmp(&s.c0, &s.c, sizeof(b2Vec2)) == 0 &&
         std::memcmp(&s.a0, &s.a, sizeof(float)) == 0;
}

struct P {
  double x, y;
};
// A bound's own distance (not a result): the root of the squares is as good as hypot here.
double dist(P a, P b) { return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y)); }

// The distance from p to the segment a-b.
double segment_distance(P p, P a, P b) {
  const double ex = b.x - a.x, ey = b.y - a.y;
  const double len2 = ex * ex + ey * ey;
  const double t =
      len2 > 0.0 ? std::clamp(((p.x - a.x) * ex + (p.y - a.y) * ey) / len2, 0.0, 1.0) : 0.0;
  return dist(p, {a.x + t * ex, a.y + t * ey});
}

}  // namespace

bool surely_never_touching(const b2TOIInput& input) {
  if (!(input.tMax >= 0.0f && input.tMax <= 1.0f)) return false;
  const bool a_stands = stands(input.sweepA), b_stands = stands(input.sweepB);
  if (!a_stands && !b_stands) return false;
  const b2DistanceProxy& mover = b_stands ? input.proxyA : input.proxyB;
  const b2DistanceProxy& stander = b_stands ? input.proxyB : input.proxyA;
  const b2Sweep& ms = b_stands ? input.sweepA : input.sweepB;
  const b2Sweep& ss = b_stands ? input.sweepB : input.sweepA;
  // The mover's core at time t is its vertices turned about its centre c(t) = (1 - t) c0 + t c:
  // within its reach of c(t), which lies on the path c0-c (t in [0, tMax], tMax <= 1), so within
  // half the path of the path's middle.
  double reach2 = 0.0;
  for (int32 i = 0; i < mover.m_count; ++i) {
    const double dx = static_cast<double>(mover.m_vertices[i].x) - ms.localCenter.x;
    const double dy = static_cast<double>(mover.m_vertices[i].y) - ms.localCenter.y;
    reach2 = std::max(reach2, dx * dx + dy * dy);
  }
  const P mid{0.5 * (static_cast<double>(ms.c0.x) + ms.c.x),
              0.5 * (static_cast<double>(ms.c0.y) + ms.c.y)};
  const double half_path = 0.5 * dist({ms.c.x, ms.c.y}, {ms.c0.x, ms.c0.y});
  // The standing core, where its sweep puts it (the same transform at every t, up to rounding).
  // (Walls, posts and nets are at angle 0: no trigonometry for them.)
  const double c = ss.a == 0.0f ? 1.0 : std::cos(static_cast<double>(ss.a));
  const double s = ss.a == 0.0f ? 0.0 : std::sin(static_cast<double>(ss.a));
  const P origin{ss.c.x - (c * ss.localCenter.x - s * ss.localCenter.y),
                 ss.c.y - (s * ss.localCenter.x + c * ss.localCenter.y)};
  const auto world = [&](const b2Vec2& v) {
    return P{origin.x + (c * v.x - s * v.y), origin.y + (s * v.x + c * v.y)};
  };
  double gap = 0.0, scale = 0.0;
  if (stander.m_count == 1 || stander.m_count == 2) {
    const P q0 = world(stander.m_vertices[0]), q1 = world(stander.m_vertices[stander.m_count - 1]);
    gap = segment_distance(mid, q0, q1);
    scale = std::max({std::abs(q0.x), std::abs(q0.y), std::abs(q1.x), std::abs(q1.y)});
  } else if (stander.m_count > 2) {
    // Any other core lies within the disc round its vertices' mean that holds them all.
    P centre{0.0, 0.0};
    for (int32 i = 0; i < stander.m_count; ++i) {
      const P w = world(stander.m_vertices[i]);
      centre = {centre.x + w.x / stander.m_count, centre.y + w.y / stander.m_count};
    }
    double radius = 0.0;
    for (int32 i = 0; i < stander.m_count; ++i)
      radius = std::max(radius, dist(world(stander.m_vertices[i]), centre));
    gap = dist(mid, centre) - radius;
    scale = std::max(std::abs(centre.x), std::abs(centre.y)) + radius;
  } else {
    return false;
  }
  // Box2D works in float: its transforms (a rotation of norm 1 +- 1e-7), the sweep's centres and
  // b2Distance round by some 1e-6 m on a field; a millimetre (and 1e-5 relative) is far above it.
  const double reach = std::sqrt(reach2) * (1.0 + 1e-6);
  scale = std::max({scale, std::abs(mid.x), std::abs(mid.y)}) + reach + half_path;
  const double margin = 1e-3 + 1e-5 * scale;
  const double total_radius = static_cast<double>(input.proxyA.m_radius) + input.proxyB.m_radius;
  const double target =
      std::max(static_cast<double>(b2_linearSlop), total_radius - 3.0 * b2_linearSlop);
  const double tolerance = 0.25 * b2_linearSlop;
  return gap - reach - half_path - margin > target + tolerance;
}

void library_time_of_impact(b2TOIOutput* output, const b2TOIInput* input) {
  static const auto f =
      box2d_library_definition<TimeOfImpact>("_Z14b2TimeOfImpactP11b2TOIOutputPK10b2TOIInput");
  f(output, input);
}

}  // namespace mslsim::engine

void b2TimeOfImpact(b2TOIOutput* output, const b2TOIInput* input) {
  ++mslsim::engine::toi_calls.calls;
  if (mslsim::engine::surely_never_touching(*input)) {
    ++mslsim::engine::toi_calls.decided;
    ++b2_toiCalls;
    output->state = b2TOIOutput::e_separated;
    output->t = input->tMax;
    return;
  }
  mslsim::engine::library_time_of_impact(output, input);
}
