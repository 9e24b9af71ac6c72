// `mslsim bench --only memory` (docs/corners.md and docs/tournament.md "Memory"): how a corner
// batch's peak resident memory grows with its episodes, and a tournament's with its games, held
// (the default result, every record kept) against streamed to a ledger (corners --no-episodes,
// tournament --no-games). Each batch runs in this process on two threads from a trimmed heap,
// with the kernel's peak-RSS mark reset before it (/proc/self/clear_refs); its growth is the peak
// above the resident size it started from. The slope between the two largest batches is the
// memory each further piece costs (the first batch also pays what is made once: the teams, the
// thread pool, SQLite's caches).
#include <malloc.h>
#include <unistd.h>

#include <filesystem>
#include <functional>
#include <fstream>
#include <string>

#include "matches/batch/batch_ledger.h"
#include "matches/corners/corner_batch.h"
#include "matches/tournament/tournament.h"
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

// The peak RSS that `run` (given a ledger, or null to hold the records) adds over the RSS it
// starts from.
double rss_growth(bool streamed, const std::function<void(const LedgerOptions*)>& run) {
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
    run(streamed ? &ledger : nullptr);
  }
  const double peak = status_bytes("VmHWM");
  remove_ledger();
  return peak - start;
}

double corner_growth(const BenchOptions& options, int situations, bool streamed) {
  CornerRequest req;
  req.config = options.config;
  req.seed = options.seed;
  req.episodes = situations;
  req.threads = 2;
  req.episode_results = !streamed;
  return rss_growth(streamed, [&](const LedgerOptions* ledger) { run_corners(req, ledger); });
}

// A round robin of two teams (thesis2013 and push_averse), `games` of each ordered pair, with
// halves of options.memory_half_duration_s: the records' memory, not the match's, is measured.
double tournament_growth(const BenchOptions& options, int games, bool streamed) {
  TournamentRequest req;
  req.config = options.config;
  req.config.set_value("referee.half_duration", options.memory_half_duration_s,
                       "--memory-half-duration");
  req.seed = options.seed;
  req.teams = {"thesis2013", "push_averse"};
  req.games = games;
  req.threads = 2;
  req.game_results = !streamed;
  return rss_growth(streamed, [&](const LedgerOptions* ledger) { run_tournament(req, ledger); });
}

// Runs of each size (`per` pieces a size unit) and the slope between the two largest.
json mode_figures(const std::vector<int>& sizes, const char* size_name, const char* piece_name,
                  double per, const std::function<double(int)>& growth_of) {
  json runs = json::array();
  const std::string per_piece = std::string("rss_growth_bytes_per_") + piece_name;
  for (int n : sizes) {
    const double growth = growth_of(n);
    runs.push_back({{size_name, n},
                    {std::string(piece_name) + "s", per * n},
                    {"rss_growth_mb", growth / 1e6},
                    {per_piece, growth / (per * n)}});
  }
  const json& first = runs[runs.size() - 2];  // the two largest: sizes >= 2 (cmd_bench.cpp)
  const json& last = runs.back();
  const std::string pieces = std::string(piece_name) + "s";
  const double d_pieces = last[pieces].get<double>() - first[pieces].get<double>();
  const double slope =
      d_pieces > 0
          ? 1e6 * (last["rss_growth_mb"].get<double>() - first["rss_growth_mb"].get<double>()) /
                d_pieces
          : 0.0;
  return {{"runs", runs}, {std::string("slope_bytes_per_") + piece_name, slope}};
}

// The first two sizes: the held records of the largest would take gigabytes.
std::vector<int> first_two(const std::vector<int>& sizes) {
  return {sizes.begin(),
          sizes.begin() + std::min<std::ptrdiff_t>(2, static_cast<std::ptrdiff_t>(sizes.size()))};
}

}  // namespace

json bench_memory(const BenchOptions& options) {
  // Corner batches of `situations`, each played with push, handle and auto.
  const double per = static_cast<double>(all_corner_strategies().size());
  const auto corners = [&](bool streamed) {
    return [&options, streamed](int n) { return corner_growth(options, n, streamed); };
  };
  json s = mode_figures(options.memory_situations, "situations", "episode", per, corners(true));
  json h = mode_figures(first_two(options.memory_situations), "situations", "episode", per,
                        corners(false));
  // Tournaments of `games` per ordered pair of two teams: two games each.
  const auto tournaments = [&](bool streamed) {
    return [&options, streamed](int n) { return tournament_growth(options, n, streamed); };
  };
  json ts = mode_figures(options.memory_games, "games_per_pair", "game", 2.0, tournaments(true));
  json th = mode_figures(first_two(options.memory_games), "games_per_pair", "game", 2.0,
                         tournaments(false));
  const double hs = h["slope_bytes_per_episode"].get<double>();
  const double ss = s["slope_bytes_per_episode"].get<double>();
  json tournament = {{"streamed", ts}, {"held", th}};
  const double ths = th["slope_bytes_per_game"].get<double>();
  const double tss = ts["slope_bytes_per_game"].get<double>();
  tournament["held_over_streamed_slope"] = tss > 0 ? json(ths / tss) : json(nullptr);
  return {{"streamed", s},
          {"held", h},
          {"held_over_streamed_slope", ss > 0 ? json(hs / ss) : json(nullptr)},
          {"tournament", tournament}};
}

}  // namespace mslsim::tools
