// Seeded random streams of the engine (DESIGN §3 determinism): each stream derives from
// (seed, episode, stream id) by a fixed splitmix64-style hash; the draws are our own
// (uniform from the top 53 bits, Box-Muller normals), so they are the same on every libstdc++.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>

namespace mslsim::engine {

// Stream ids: one per robot's sensors (robot index 0..9), one for impacts, one for captures.
inline constexpr std::uint64_t kStreamSensorsBase = 0x100;
inline constexpr std::uint64_t kStreamImpacts = 0x200;
inline constexpr std::uint64_t kStreamCaptures = 0x201;

// splitmix64 finaliser (Steele, Lea, Flood 2014).
constexpr std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

constexpr std::uint64_t derive_stream_seed(std::uint64_t seed, std::uint64_t episode,
                                           std::uint64_t stream) {
  return splitmix64(splitmix64(splitmix64(seed) ^ episode) ^ stream);
}

class RandomStream {
 public:
  explicit RandomStream(std::uint64_t state = 0) : state_(state) {}

  std::uint64_t next_u64() {
    state_ += 0x9E3779B97F4A7C15ULL;
    std::uint64_t z = state_;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  // Uniform in [0, 1).
  double uniform() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }
  // Standard normal by Box-Muller (one of the pair; simple and portable).
  double normal() {
    const double u1 = 1.0 - uniform();  // (0, 1]
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }

 private:
  std::uint64_t state_;
};

}  // namespace mslsim::engine
