// A batch (matches/batch/batch.h) kept in a ledger (matches/batch/ledger.h, docs/design.md §5b):
// the pieces the ledger holds are not played again, every finished piece is recorded as it
// finishes, and a stop request (SIGINT, SIGTERM) ends the batch cleanly with everything that
// finished recorded. The one path behind `corners`, `sweep` and `tournament`, with a ledger or
// without.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "matches/batch/batch.h"
#include "matches/batch/ledger.h"

namespace mslsim {

// What the command line gives: --ledger F and --resume, and the stop flag of its signal handler.
struct LedgerOptions {
  std::string path;
  bool resume = false;
  std::function<bool()> stop_requested;  // polled before each piece is started
};

// A batch stopped before its end by stop_requested: what finished is committed to the ledger.
class BatchStopped : public std::runtime_error {
 public:
  BatchStopped(const std::string& path, std::int64_t recorded, std::int64_t total,
               const std::string& unit);
  std::string path;
  std::int64_t recorded = 0;  // pieces in the ledger now
  std::int64_t total = 0;
};

// This call's pace, for a result's "timing" only: its wall-clock seconds, the pieces it played,
// and the pieces a resumed ledger held (played by an earlier run).
struct BatchPace {
  double wall_s = 0.0;
  std::int64_t played = 0;
  std::set<std::int64_t> from_ledger;
};

struct RecordedBatch {
  std::int64_t pieces = 0;
  PlayPiece play;
  int threads = 1;
  // The result of the whole batch from every piece's record in piece order.
  std::function<nlohmann::json(const std::vector<nlohmann::json>& records, const BatchPace& pace)>
      result;
  // A progress line on stderr (matches/batch/batch_progress.h: "corners: 120/300 episodes, ...");
  // empty: none.
  std::string progress_label;
  double progress_interval_s = 1.0;
  std::string unit = "pieces";  // what a piece is called in messages ("episodes", "games")
  std::string
      progress_detail;  // what the pieces are made of ("300 situations x 3 strategies"); "" none
  // Set: the records are streamed, not held (memory flat in the pieces): each record is given
  // here once, on one thread at a time: first those a resumed ledger holds (piece order), then
  // each played piece's as it finishes; `result` is then called with no records.
  std::function<void(std::int64_t piece, const nlohmann::json& record)> stream;
  // Streamed with a ledger: called once the records a resumed ledger held have been streamed,
  // before any played piece's (a streamed batch's pace counts only what this run played).
  std::function<void()> streamed_from_ledger;
};

// Plays the batch and returns its result. With a ledger: a finished ledger gives its stored
// result without playing; otherwise the pieces it holds are taken as done, each piece played
// here is recorded, and the result is stored in it ("timing" also says how many pieces came
// from the ledger). Throws BatchStopped when stopped before the end, InputError when the
// ledger is refused. Under MPI ranks (matches/batch/batch_ranks.h) rank 0 alone opens, writes and
// finishes the ledger and returns the result ("timing" has "ranks"); every other rank plays what
// rank 0 hands out, never touches the file, and returns null.
nlohmann::json run_recorded_batch(const RecordedBatch& batch, const LedgerOptions* ledger = nullptr,
                                  const nlohmann::json& identity = nlohmann::json::object(),
                                  const std::optional<LedgerTable>& table = std::nullopt);

}  // namespace mslsim
