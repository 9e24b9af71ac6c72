// The default team: what --home and --away play when none is given, and what
// `config dump` shows. Its preset's values are the embedded agents.* defaults.
#pragma once

#include <string_view>

namespace mslsim {

inline constexpr std::string_view kDefaultTeam = "thesis2013";

}  // namespace mslsim
