// The overrides' surface (box2d_overrides.h), built with or without the overrides themselves.
#include "engine/box2d_overrides/box2d_overrides.h"

#include "engine/box2d_overrides/internal.h"

namespace mslsim::engine {

namespace box2d_overrides {
std::atomic<bool> wall_clock{false};
}  // namespace box2d_overrides

bool box2d_overrides_built() { return MSLSIM_BOX2D_OVERRIDES_BUILT != 0; }

int box2d_overrides_linked() {
  const Box2dOverrideCounts counts = box2d_override_calls();  // refers to every override file
  return static_cast<int>(counts.size());
}

void set_box2d_wall_clock_timer(bool on) {
  box2d_overrides::wall_clock.store(on, std::memory_order_relaxed);
}

std::string_view box2d_override_name(Box2dOverride which) {
  switch (which) {
    case Box2dOverride::TimerConstructor: return "b2Timer::b2Timer";
    case Box2dOverride::TimerReset: return "b2Timer::Reset";
    case Box2dOverride::TimerGetMilliseconds: return "b2Timer::GetMilliseconds";
    case Box2dOverride::PolygonComputeAabb: return "b2PolygonShape::ComputeAABB";
    case Box2dOverride::FixtureSynchronize: return "b2Fixture::Synchronize";
    case Box2dOverride::BodySynchronizeFixtures: return "b2Body::SynchronizeFixtures";
    case Box2dOverride::TimeOfImpact: return "b2TimeOfImpact";
    case Box2dOverride::CollidePolygons: return "b2CollidePolygons";
    case Box2dOverride::CollideEdgeAndPolygon: return "b2CollideEdgeAndPolygon";
  }
  return "?";
}

Box2dOverrideCounts box2d_override_calls() {
  Box2dOverrideCounts counts{};
#if MSLSIM_BOX2D_OVERRIDES_BUILT
  box2d_overrides::read_timer_calls(counts);
  box2d_overrides::read_fixture_boxes_calls(counts);
  box2d_overrides::read_time_of_impact_calls(counts);
  box2d_overrides::read_collide_calls(counts);
#endif
  return counts;
}

}  // namespace mslsim::engine
