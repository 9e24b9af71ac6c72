// `mslsim bench`: each part of the simulator measures itself against a baseline run in the
// same process and reports ratios (DESIGN §5, mslsim.bench/1). Wall-clock time is used here
// and only here (and in results' "timing").
#pragma once

#include <cstdint>

#include <nlohmann/json.hpp>

#include "matches/config.h"

namespace mslsim::tools {

struct BenchOptions {
  Config config;
  std::uint64_t seed = 1;
  double min_time_s = 0.3;  // minimum wall time per measurement
  bool quick = false;       // --quick: fewer repeats (smoke runs in the test suite)
};

nlohmann::json bench_engine(const BenchOptions& options);    // bench_engine.cpp
nlohmann::json bench_strategy(const BenchOptions& options);  // bench_strategy.cpp
nlohmann::json bench_agents(const BenchOptions& options);    // bench_agents.cpp
nlohmann::json bench_matches(const BenchOptions& options);   // bench_matches.cpp

}  // namespace mslsim::tools
