// Scenes shared by `mslsim bench --only strategy` and the Google Benchmark micro-benchmarks
// (STYLE: one set of situations for tests, benchmarks and tools). Deterministic from a seed.
#pragma once

#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

#include "strategy/strategy.h"

namespace mslsim::strategy::bench {

class SceneRng {
 public:
  explicit SceneRng(std::uint64_t seed) : engine_(seed ^ 0x5eed5eed5eedULL) {}
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * (static_cast<double>(engine_() >> 11) * 0x1.0p-53);
  }

 private:
  std::mt19937_64 engine_;
};

// The 2013 field (18 x 12 m) at 0.1 m: 120 x 180 cells.
inline FieldGrid field_grid() { return FieldGrid{-6.0, 6.0, -9.0, 9.0, 120, 180}; }

// Twelve Gaussian bells (robots of both teams, ball, goal attraction), like Figure 2.12.
inline MuField twelve_bells(std::uint64_t seed) {
  SceneRng rng(seed);
  MuField f;
  for (int k = 0; k < 12; ++k) {
    MuFunction b;
    b.kind = MuKind::GaussianBell;
    b.beta = k < 6 ? -rng.uniform(0.5, 1.0) : rng.uniform(0.5, 1.0);
    b.a = {rng.uniform(-6, 6), rng.uniform(-9, 9)};
    b.sigma = rng.uniform(0.5, 2.0);
    f.sub_fields.push_back(b);
  }
  return f;
}

// Push-angle requests whose direction is reachable (made by the forward model), both models.
inline std::vector<PushAngleRequest> push_angle_cases(std::uint64_t seed, int n,
                                                      PushAngleMethod method) {
  SceneRng rng(seed);
  std::vector<PushAngleRequest> out;
  for (int i = 0; i < n; ++i) {
    PushAngleRequest r;
    r.model = i % 2 ? ImpactModel::Rigid : ImpactModel::Thesis;
    r.v1 = {rng.uniform(-5, 5), rng.uniform(-5, 5)};
    r.vr = {rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5)};
    double phi = rng.uniform(0, 2 * std::numbers::pi);
    if (!ball_arrives(r.v1, r.vr, phi)) phi += std::numbers::pi;
    r.v2 = forward_impact(r.v1, r.vr, phi, r.model, r.coeffs);
    r.method = method;
    r.step = 0.01;
    out.push_back(r);
  }
  return out;
}

struct DynamicCase {
  Vec2 v1, v2;
  ImpactModel model;
};
inline std::vector<DynamicCase> dynamic_cases(std::uint64_t seed, int n) {
  SceneRng rng(seed);
  std::vector<DynamicCase> out;
  for (int i = 0; i < n; ++i) {
    out.push_back({{rng.uniform(-5, 5), rng.uniform(-5, 5)},
                   {rng.uniform(-5, 5), rng.uniform(-5, 5)},
                   i % 2 ? ImpactModel::Rigid : ImpactModel::Thesis});
  }
  return out;
}

inline std::vector<TrajectoryRequest> trajectory_cases(std::uint64_t seed, int n, bool timed) {
  SceneRng rng(seed);
  std::vector<TrajectoryRequest> out;
  for (int i = 0; i < n; ++i) {
    TrajectoryRequest r;
    r.vmax = 5.0;
    r.amax = 2.5;
    r.from.pos = {rng.uniform(-6, 6), rng.uniform(-9, 9)};
    r.to.pos = {rng.uniform(-6, 6), rng.uniform(-9, 9)};
    r.from.vel = {rng.uniform(-2, 2), rng.uniform(-2, 2)};
    r.to.vel = {rng.uniform(-2, 2), rng.uniform(-2, 2)};
    if (timed) r.time = plan_trajectory(r).duration * rng.uniform(1.0, 1.5);
    out.push_back(r);
  }
  return out;
}

}  // namespace mslsim::strategy::bench
