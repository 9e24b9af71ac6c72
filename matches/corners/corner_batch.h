// A corner batch (docs/design.md §5 `mslsim corners`) as pieces for run_batch
// (matches/batch/batch.h): piece i is this shard's episode i / (D S) played with noise draw (i / S)
// % D and strategy i % S (D draws, S strategies), its record an episode record (corner_results.h).
// The teams are loaded and validated once.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "matches/batch/batch.h"
#include "matches/batch/batch_progress.h"
#include "matches/corners/corner_episode.h"
#include "matches/match/log_folder_health.h"
#include "matches/corners/corner_request.h"
#include "matches/corners/corner_tally.h"

namespace mslsim {

class CornerBatch {
 public:
  explicit CornerBatch(const CornerRequest& request);  // InputError on bad teams or counts
  std::int64_t pieces() const;
  std::int64_t situations() const;  // this shard's episodes (each played once per strategy)
  nlohmann::json play(std::int64_t piece) const;  // thread-safe: the episode's record
  // mslsim.corners/1 of the records of every piece, in piece order.
  nlohmann::json result(const std::vector<nlohmann::json>& records, double wall_s) const;
  // The same from a tally of the records (--no-episodes): no "episode_results", no "situations".
  nlohmann::json result(const CornerTally& tally, double wall_s) const;
  const CornerRequest& request() const { return req_; }
  const CornerTeams& teams() const { return teams_; }
  const std::vector<std::string>& strategy_names() const { return names_; }
  // The run's configuration hash: the world and both teams' resolved parameters (team_file.h).
  std::string config_hash() const;
  // Why --log-dir stopped logging, when it did (matches/match/log_folder_health.h).
  std::optional<std::string> log_failure() const { return logs_ ? logs_->failure() : std::nullopt; }
  void log_failed(const std::string& what) const {
    if (logs_) logs_->stop(what);
  }

 private:
  CornerRequest req_;
  CornerRequest unlogged_;  // req_ without --log-dir: what is played once logging stopped
  std::shared_ptr<LogFolderHealth> logs_;
  std::vector<std::string> names_;
  CornerTeams teams_;
  std::vector<int> mine_;
};

struct LedgerOptions;   // matches/batch/batch_ledger.h
class CornerCsvStream;  // matches/corners/corner_episode_csv.h

// The whole batch: mslsim.corners/1 with per-episode records (so shards merge exactly). With a
// ledger (--ledger, --resume) it is resumable; a stop request throws BatchStopped. On an MPI
// rank other than 0: null (rank 0 has the records, the result and the ledger).
// When `log_failure` is given, a --log-dir that stopped logging is told there (the result is
// still whole); without it, that is an InputError after the batch.
// Without episode results (request.episode_results false) the records are streamed: to the
// ledger, and to `table` (committed when the batch is whole), and the result is the tally's.
nlohmann::json run_corners(const CornerRequest& request, const LedgerOptions* ledger = nullptr,
                           std::optional<std::string>* log_failure = nullptr,
                           CornerCsvStream* table = nullptr);

}  // namespace mslsim
