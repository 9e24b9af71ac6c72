// A portable seeded generator for the strategy tests (no std distributions: their output
// differs between standard libraries).
#pragma once

#include <cstdint>
#include <random>

#include "strategy/strategy.h"

namespace mslsim::strategy::test {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  double uniform(double lo, double hi) {
    const double u = static_cast<double>(engine_() >> 11) * 0x1.0p-53;
    return lo + (hi - lo) * u;
  }
  Vec2 vec(double lo, double hi) { return {uniform(lo, hi), uniform(lo, hi)}; }

 private:
  std::mt19937_64 engine_;
};

}  // namespace mslsim::strategy::test
