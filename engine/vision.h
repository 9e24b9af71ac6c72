// One robot's vision frame from the truth (internal): noise per SensorParams scaled by
// sensors.noise, the CAMBADA ball model sigma(d) = a d^2 + b d + c, and the vision range.
#pragma once

#include "engine/engine.h"
#include "engine/random_stream.h"

namespace mslsim::engine {

// Ball position sigma at distance d (m), unscaled.
double ball_sigma(const SensorParams& params, double distance);

// The frame robot `viewer` (index into truth.robots) sees now. With params.noise == 0 the
// stream is not drawn from and the frame is the exact truth.
Observation capture_observation(const WorldState& truth, std::size_t viewer,
                                const SensorParams& params, RandomStream& rng);
// The same frame written into `out` (every field; its robot list keeps its storage, so a
// recycled frame needs no allocation).
void capture_observation(const WorldState& truth, std::size_t viewer, const SensorParams& params,
                         RandomStream& rng, Observation& out);

}  // namespace mslsim::engine
