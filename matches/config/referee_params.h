// The referee's parameters from the configuration: the only place that reads `referee.*` keys.
#pragma once

#include <span>

#include "matches/config/config.h"
#include "matches/config/param_binding.h"
#include "referee/referee.h"

namespace mslsim {

// One referee.* key and the field of RefereeParams it sets (matches/config/param_binding.h).
using RefereeParamBinding = ParamBinding<referee::RefereeParams>;
// Every referee.* key of the schema, each once.
std::span<const RefereeParamBinding> referee_param_bindings();

// Throws InputError when positioning_time is below positioning_min_time.
referee::RefereeParams referee_params(const Config& config);

}  // namespace mslsim
