// The files of tools/web/ (the replay and report pages' style, markup and scripts), embedded at
// build time by matches/embed_config.cmake into the generated web_assets.cpp.
#pragma once

#include <span>

#include "matches/config/config_fragments.h"

namespace mslsim {

std::span<const ConfigFragment> web_assets();  // name: the file's name, text: its contents

}  // namespace mslsim
