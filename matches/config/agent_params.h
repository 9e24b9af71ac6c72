// The agents' parameters from the configuration (docs/design.md §5): every agents.* key of
// matches/config/agents.json, read here and nowhere else.
#pragma once

#include <span>
#include <string_view>

#include "agents/params.h"
#include "matches/config/config.h"

namespace mslsim {

// One agents.* key and the field of AgentParams it sets: exactly one of the accessors is given,
// by the key's type (a string key is a choice between named values).
struct AgentParamBinding {
  std::string_view key;
  double& (*number)(agents::AgentParams&) = nullptr;
  int& (*integer)(agents::AgentParams&) = nullptr;
  bool& (*flag)(agents::AgentParams&) = nullptr;
  void (*set_text)(agents::AgentParams&, std::string_view) = nullptr;
  std::string_view (*text)(const agents::AgentParams&) = nullptr;
};
// Every agents.* key of the schema, each once.
std::span<const AgentParamBinding> agent_param_bindings();

// Throws InputError when values are inconsistent with each other (e.g. the push ranking's
// maxima summing above 1, thesis (3.3)).
agents::AgentParams agent_params(const Config& config);

}  // namespace mslsim
