// Seeded random streams of the engine (docs/design.md §3 determinism): each stream derives from
// (seed, episode, stream id) by a fixed splitmix64-style hash; the draws are our own
// (uniform from the top 53 bits, polar-method normals), so they are the same on every libstdc++.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>

#include "messages/seed_mix.h"

namespace mslsim::engine {

// Stream ids: one per robot's sensors (robot index 0..9), one for impacts, one for captures,
// one for the kickers' spread.
inline constexpr std::uint64_t kStreamSensorsBase = 0x100;
inline constexpr std::uint64_t kStreamImpacts = 0x200;
inline constexpr std::uint64_t kStreamCaptures = 0x201;
inline constexpr std::uint64_t kStreamKicks = 0x202;

// One splitmix64 step from x (messages/seed_mix.h).
constexpr std::uint64_t splitmix64(std::uint64_t x) { return mix64(x + kGoldenGamma); }

constexpr std::uint64_t derive_stream_seed(std::uint64_t seed, std::uint64_t episode,
                                           std::uint64_t stream) {
  return splitmix64(splitmix64(splitmix64(seed) ^ episode) ^ stream);
}

class RandomStream {
 public:
  explicit RandomStream(std::uint64_t state = 0) : state_(state) {}

  std::uint64_t next_u64() { return mix64(state_ += kGoldenGamma); }
  // Uniform in [0, 1).
  double uniform() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }
  // Standard normal by Marsaglia's polar method (portable, no trigonometry): a point drawn
  // uniformly in the unit disc gives two independent normals, one now and one at the next call
  // (the vision noise draws some twenty per frame: one logarithm and square root per pair).
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double u = 0.0, v = 0.0, s = 0.0;
    do {
      u = 2.0 * uniform() - 1.0;
      v = 2.0 * uniform() - 1.0;
      s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    const double f = std::sqrt(-2.0 * std::log(s) / s);
    spare_ = v * f;
    has_spare_ = true;
    return u * f;
  }

 private:
  std::uint64_t state_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace mslsim::engine
