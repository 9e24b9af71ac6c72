// The agents' parameters from the configuration (docs/design.md §5): every agents.* key of
// matches/config/agents.json, read here and nowhere else.
#pragma once

#include <span>
#include <string>

#include "agents/params.h"
#include "matches/config/config.h"
#include "matches/config/param_binding.h"

namespace mslsim {

// One agents.* key and the field of AgentParams it sets (matches/config/param_binding.h).
using AgentParamBinding = ParamBinding<agents::AgentParams>;
// Every agents.* key of the schema, each once.
std::span<const AgentParamBinding> agent_param_bindings();

// Throws InputError when values are inconsistent with each other (e.g. the push ranking's
// maxima summing above 1, thesis (3.3)).
agents::AgentParams agent_params(const Config& config);

// (3.3): the push ranking's maxima (the keeper partial's among them) sum to at most 1, else an
// InputError naming the keys and `where` (a team, before any play; "" inside agent_params).
void check_push_maxima(const Config& config, const std::string& where);

}  // namespace mslsim
