// A grid parameter on the command line (`sweep --param`, `tournament --vary`): "KEY=V1,V2,...",
// KEY a schema key, agents.K (both teams) or home.agents.K / away.agents.K (one team), each
// value read and validated as --set reads it.
#pragma once

#include <string>

#include "matches/config/param_grid.h"

namespace mslsim::tools {

// InputError naming `flag`, the text and why: no '=' or no values, an unknown key or team, a
// value of the wrong type, out of range, NaN, or empty.
GridParam parse_grid_param(const std::string& text, const std::string& flag);

}  // namespace mslsim::tools
