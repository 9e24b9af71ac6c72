// `mslsim bench`: each part of the simulator measures itself against a baseline run in the
// same process and reports ratios (docs/design.md §5, mslsim.bench/1). Wall-clock time is used here
// and only here (and in results' "timing").
#pragma once

#include <chrono>
#include <cstdint>
#include <ctime>
#include <vector>

#include <nlohmann/json.hpp>

#include "matches/config/config.h"

namespace mslsim::tools {

struct BenchOptions {
  Config config;
  std::uint64_t seed = 1;
  double min_time_s = 0.3;  // minimum wall time per measurement
  bool quick = false;       // --quick: fewer repeats (smoke runs in the test suite)
  // --memory-situations: the corner batches of the memory part (situations, x 3 strategies)
  std::vector<int> memory_situations = {333, 3333};
  // --memory-games: the tournaments of the memory part (games of each ordered pair of two teams)
  std::vector<int> memory_games = {50, 500};
  double memory_half_duration_s = 4.0;  // --memory-half-duration: those games' halves, s
};

nlohmann::json bench_engine(const BenchOptions& options);    // bench_engine.cpp
nlohmann::json bench_strategy(const BenchOptions& options);  // bench_strategy.cpp
nlohmann::json bench_agents(const BenchOptions& options);    // bench_agents.cpp
nlohmann::json bench_matches(const BenchOptions& options);   // bench_matches.cpp
// A corner batch's peak RSS growth per episode and a tournament's per game, held against
// streamed (bench_memory.cpp).
nlohmann::json bench_memory(const BenchOptions& options);
// The ledger writing `records` (corner episode records) for at least min_time_s, against a
// corner piece's CPU time: ledger_us_per_piece, ledger_over_corner_piece (bench_ledger.cpp).
nlohmann::json bench_ledger(const nlohmann::json& records, double piece_cpu_s, double min_time_s);

// Wall and CPU time of a stretch of work. On a machine shared with other jobs the wall time
// also counts the time this process waited for a core; the CPU time does not, so the ratios
// against a baseline are reported from CPU time (both are given). Thread CPU time for work on
// the calling thread, process CPU time for work handed to a thread pool of one.
class Stopwatch {
 public:
  enum class Cpu { Thread, Process };
  explicit Stopwatch(Cpu cpu = Cpu::Thread)
      : clock_(cpu == Cpu::Thread ? CLOCK_THREAD_CPUTIME_ID : CLOCK_PROCESS_CPUTIME_ID),
        wall0_(std::chrono::steady_clock::now()),
        cpu0_(cpu_now()) {}
  double wall_s() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0_).count();
  }
  double cpu_s() const { return cpu_now() - cpu0_; }

 private:
  double cpu_now() const {
    timespec ts{};
    clock_gettime(clock_, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
  }
  clockid_t clock_;
  std::chrono::steady_clock::time_point wall0_;
  double cpu0_;
};

// Bare Box2D stepping the bodies of a World (engine/box2d_baseline.h) with the scripted drive
// the engine benchmark uses, for at least min_time_s: CPU and wall microseconds per step.
struct Box2dFloor {
  double cpu_us_per_step = 0.0;
  double wall_us_per_step = 0.0;
  long steps = 0;
};
Box2dFloor measure_box2d_floor(const Config& config, double min_time_s);  // bench_matches.cpp

}  // namespace mslsim::tools
