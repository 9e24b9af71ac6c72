// The corner benchmark (issue 6, DESIGN §5 mslsim.corners/1): seeded active-corner situations
// for the home team, played from the referee's CORNER to the end of the episode (a goal, the
// ball out, lost to an opponent, or corner.duration seconds after START), for the strategies
// push (the corner play must push), handle (receive, turn, shoot) and auto (the skill selector
// decides). Paired: episode k is the same situation and noise for every strategy.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "agents/params.h"
#include "engine/messages.h"
#include "matches/batch.h"
#include "matches/config.h"
#include "matches/match_loop.h"

namespace mslsim {

enum class CornerOutcome : std::uint8_t { Goal, Saved, Blocked, Intercepted, Out, Timeout, Failed };
inline constexpr int kCornerOutcomeCount = 7;
std::string_view to_string(CornerOutcome o);

// Episode k's situation: derived from (seed, k) only, never from the strategy.
struct CornerSituation {
  int episode = 0;
  double corner_x_sign = 1.0;     // +1: the corner at +x, -1: at -x (home attacks +y)
  double receiver_dist = 0.0;     // m from the goal line: the pusher / receiver spot
  double receiver_x = 0.0;        // m lateral offset towards the ball
  Pose home_start[kRobotsPerTeam];  // where the robots are at the CORNER command; the
  Pose away_start[kRobotsPerTeam];  // positioning phase moves them to their set-play places
};

CornerSituation corner_situation(const Config& config, std::uint64_t seed, int episode);

struct CornerEpisode {
  int episode = 0;
  agents::CornerStrategy strategy = agents::CornerStrategy::Auto;
  CornerOutcome outcome = CornerOutcome::Failed;
  double time_to_goal = 0.0;  // s from START, goals only
  std::string chosen;         // auto: the skill the corner taker chose ("push", "pass", ... or "none")
  std::string failure;        // failed: the reason
  double simulated_s = 0.0;
};

struct Shard {
  int index = 1;  // 1..count
  int count = 1;
};
Shard parse_shard(const std::string& text);  // "K/N"; InputError naming --shard
// "push", "handle", "auto" -> strategies; InputError naming --strategy for anything else.
std::vector<agents::CornerStrategy> parse_corner_strategies(const std::vector<std::string>& names);

struct CornerRequest {
  Config config;
  std::uint64_t seed = 1;
  int episodes = 100;
  std::vector<agents::CornerStrategy> strategies{agents::CornerStrategy::Push,
                                                 agents::CornerStrategy::Handle,
                                                 agents::CornerStrategy::Auto};
  std::string home = "thesis2013";
  std::string away = "thesis2013";
  int threads = 1;
  Shard shard;
  std::optional<std::string> log_dir;
  bool progress = false;  // a progress line on stderr
};

// One episode (used by the batch and by tests).
CornerEpisode play_corner_episode(const CornerRequest& request, int episode, agents::CornerStrategy strategy);

// A corner batch as pieces for run_batch (matches/batch.h): piece i is this shard's episode
// i / S played with strategy i % S (S strategies). The teams are loaded and validated once.
class CornerBatch {
 public:
  explicit CornerBatch(const CornerRequest& request);  // InputError on bad teams or counts
  std::int64_t pieces() const;
  nlohmann::json play(std::int64_t piece) const;  // thread-safe: the episode's record
  // mslsim.corners/1 of the records of every piece, in piece order.
  nlohmann::json result(const std::vector<nlohmann::json>& records, double wall_s) const;
  const CornerRequest& request() const { return req_; }

 private:
  CornerRequest req_;
  std::vector<std::string> names_;
  TeamSpec home_, away_;
  std::optional<ResolvedMatch> resolved_;
  std::vector<int> mine_;
};

// "corners: 120/300 episodes, 41.2 /s" on stderr, at most every interval_s (and at the end).
class BatchProgressLine {
 public:
  BatchProgressLine(std::string label, std::int64_t total, double interval_s);
  void count(std::int64_t done_now);

 private:
  std::string label_;
  std::int64_t total_ = 0, done_ = 0;
  double interval_s_ = 1.0;
  std::chrono::steady_clock::time_point start_, last_;
};

struct LedgerOptions;  // matches/batch_ledger.h

// The whole batch: mslsim.corners/1 with per-episode records (so shards merge exactly). With a
// ledger (--ledger, --resume) it is resumable; a stop request throws BatchStopped.
nlohmann::json run_corners(const CornerRequest& request, const LedgerOptions* ledger = nullptr);

// Statistics of a list of episode records (the "strategies" and "paired" blocks).
nlohmann::json corner_statistics(const nlohmann::json& episodes, const std::vector<std::string>& strategies);

// Shard results of the same work -> exactly the unsharded result (outside "timing").
nlohmann::json merge_corner_results(const std::vector<nlohmann::json>& shards);

// A terminal table of a result.
std::string corner_table(const nlohmann::json& result);

}  // namespace mslsim
