// The engine's parameters from the configuration (the only place that reads the engine's
// keys of matches/config/engine.json).
#pragma once

#include "engine/engine.h"
#include "matches/config/config.h"

namespace mslsim {

// Throws InputError when the combination of values is inconsistent (e.g. lob angles).
engine::EngineParams engine_params(const Config& config);

}  // namespace mslsim
