// The schema fragments of matches/config/*.json, embedded at build time (generated
// config_fragments.cpp; see matches/embed_config.cmake).
#pragma once

#include <span>
#include <string_view>

namespace mslsim {

struct ConfigFragment {
  std::string_view name;  // file name, e.g. "engine.json"
  std::string_view text;  // its JSON text
};

std::span<const ConfigFragment> config_fragments();

}  // namespace mslsim
