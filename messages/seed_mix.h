// The one seed mixer of mslsim (part of the header-only `messages` target, so that the agents
// may use it): splitmix64's output function. Every random stream derives from the master seed
// through it (docs/design.md §3 determinism): the engine's streams (engine/random_stream.h), the
// corner situations (matches/corner_benchmark.cpp), the agents' seeds
// (matches/match/match_loop.cpp).
#pragma once

#include <cstdint>

#include "messages/messages.h"

namespace mslsim {

// 2^64 / phi, splitmix64's increment (Steele, Lea, Flood 2014).
inline constexpr std::uint64_t kGoldenGamma = 0x9E3779B97F4A7C15ULL;

// splitmix64's finaliser: a bijection of the 64-bit words whose every output bit depends on
// every input bit. A splitmix64 stream is mix64(state += kGoldenGamma).
constexpr std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

// A team's agents key their seed (already mixed per team) with this, so that two teams given
// the same seed still draw apart: kGoldenGamma for home, xxHash's PRIME64_2 for away.
constexpr std::uint64_t team_key(Team t) {
  return t == Team::Home ? kGoldenGamma : 0xC2B2AE3D27D4EB4FULL;
}

}  // namespace mslsim
