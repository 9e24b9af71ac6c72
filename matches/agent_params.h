// The agents' parameters from the configuration (DESIGN §5): every agents.* key of
// matches/config/agents.json, read here and nowhere else.
#pragma once

#include "agents/params.h"
#include "matches/config.h"

namespace mslsim {

// Throws InputError when values are inconsistent with each other (e.g. the push ranking's
// maxima summing above 1, thesis (3.3)).
agents::AgentParams agent_params(const Config& config);

}  // namespace mslsim
