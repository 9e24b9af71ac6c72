// What the corner tests share: a small request at the defaults (seed 11) and a result without its
// wall-clock figures, to compare results of the same work.
#pragma once

#include <nlohmann/json.hpp>

#include "matches/corners/corner_request.h"

namespace mslsim::testing {

inline CornerRequest small_corner_request(int episodes) {
  CornerRequest r;
  r.config = Config::defaults();
  r.seed = 11;
  r.episodes = episodes;
  return r;
}

inline nlohmann::json without_timing(nlohmann::json j) {
  j.erase("timing");
  return j;
}

}  // namespace mslsim::testing
