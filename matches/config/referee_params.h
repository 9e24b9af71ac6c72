// The referee's parameters from the configuration: the only place that reads `referee.*` keys.
#pragma once

#include "matches/config/config.h"
#include "referee/referee.h"

namespace mslsim {

referee::RefereeParams referee_params(const Config& config);

}  // namespace mslsim
