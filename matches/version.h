// The binary's version (docs/design.md §5b: results and log headers name it): the project version
// and the commit it was built from, "0.1.0+g<12 hex digits>", with ".dirty" when the working tree
// had changes; written at every build by matches/write_version.cmake (git), "0.1.0+unknown" without
// git.
#pragma once

#include <string_view>

namespace mslsim {

std::string_view mslsim_version();

}  // namespace mslsim
