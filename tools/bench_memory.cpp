// `mslsim bench --only memory` (docs/corners.md "Memory"): how a corner batch's peak resident
// memory grows with its episodes, held (the default result, every record kept) against streamed
// to a ledger (--no-episodes --ledger). Each batch runs in this process on two threads from a
// trimmed heap, with the kernel's peak-RSS mark reset before it (/proc/self/clear_refs); its
// growth is the peak above the resident size it started from. The slope between the two largest
// batches is the memory each further episode costs (the first batch also pays what is made once:
// the teams, the thread pool, SQLite's caches).
#include <malloc.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "matches/batch/batch_ledger.h"
#include "matches/corners/corner_batch.h"
#include "tools/bench.h"

namespace mslsim::tools {

namespace {

using nlohmann::json;

// A line "NAME:   N kB" of /proc/self/status, in bytes.
double status_bytes(const std::string& name) {
  std::ifstream in("/proc/self/status");
  std::string key;
  while (in >> key) {
    if (key == name + ":") {
      double kb = 0.0;
      in >> kb;
      return 1024.0 * kb;
    }
    std::string rest;
    std::getline(in, rest);
  }
  return 0.0;
}

// The peak RSS a batch of `situations` adds over the RSS it starts from.
double rss_growth(const BenchOptions& options, int situations, bool streamed) {
  CornerRequest req;
  req.config = options.config;
  req.seed = options.seed;
  req.episodes = situations;
  req.threads = 2;
  req.episode_results = !streamed;
  const std::filesystem::path ledger_path =
      std::filesystem::temp_directory_path() /
      ("mslsim_bench_memory_" + std::to_string(::getpid()) + ".ledger");
  const auto remove_ledger = [&] {
    for (const char* s : {"", "-wal", "-shm"}) std::filesystem::remove(ledger_path.string() + s);
  };
  remove_ledger();
  ::malloc_trim(0);
  std::ofstream("/proc/self/clear_refs") << "5";  // the peak mark back to the current RSS
  const double start = status_bytes("VmRSS");
  {
    const LedgerOptions ledger{ledger_path.string(), false, {}};
    const json result = run_corners(req, streamed ? &ledger : nullptr);
  }
  const double peak = status_bytes("VmHWM");
  remove_ledger();
  return peak - start;
}

json mode_figures(const BenchOptions& options, const std::vector<int>& sizes, bool streamed) {
  json runs = json::array();
  const double per = static_cast<double>(all_corner_strategies().size());
  for (int n : sizes) {
    const double growth = rss_growth(options, n, streamed);
    runs.push_back({{"situations", n},
                    {"episodes", per * n},
                    {"rss_growth_mb", growth / 1e6},
                    {"rss_growth_bytes_per_episode", growth / (per * n)}});
  }
  const json& first = runs[runs.size() - 2];  // the two largest: sizes >= 2 (cmd_bench.cpp)
  const json& last = runs.back();
  const double d_episodes = last["episodes"].get<double>() - first["episodes"].get<double>();
  const double slope =
      d_episodes > 0
          ? 1e6 * (last["rss_growth_mb"].get<double>() - first["rss_growth_mb"].get<double>()) /
                d_episodes
          : 0.0;
  return {{"runs", runs}, {"slope_bytes_per_episode", slope}};
}

}  // namespace

json bench_memory(const BenchOptions& options) {
  // Situations of each batch (each played with push, handle and auto): held only up to the
  // second size (the held records of the largest would take gigabytes).
  const std::vector<int> streamed = options.memory_situations;
  std::vector<int> held(
      streamed.begin(),
      streamed.begin() + std::min<std::ptrdiff_t>(2, static_cast<std::ptrdiff_t>(streamed.size())));
  json s = mode_figures(options, streamed, true);
  json h = mode_figures(options, held, false);
  const double hs = h["slope_bytes_per_episode"].get<double>();
  const double ss = s["slope_bytes_per_episode"].get<double>();
  return {{"streamed", s},
          {"held", h},
          {"held_over_streamed_slope", ss > 0 ? json(hs / ss) : json(nullptr)}};
}

}  // namespace mslsim::tools
