// The engine's parameters from the configuration: the only place that reads the engine's keys
// of matches/config/engine.json.
#pragma once

#include <span>

#include "engine/engine.h"
#include "matches/config/config.h"
#include "matches/config/param_binding.h"

namespace mslsim {

// One engine key and the field of EngineParams it sets (matches/config/param_binding.h).
using EngineParamBinding = ParamBinding<engine::EngineParams>;
// Every engine key of the schema (sim.*, field.*, ball.*, robot.*, impact.*, sensors.*), each once.
std::span<const EngineParamBinding> engine_param_bindings();

// Throws InputError when the combination of values is inconsistent (e.g. lob angles).
engine::EngineParams engine_params(const Config& config);

}  // namespace mslsim
