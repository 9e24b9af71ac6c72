// A batch of independent pieces: the one runner behind `corners`, `sweep` and `tournament`
// (docs/design.md §5b ledger, §5c MPI). Piece i (0 <= i < pieces) is played by a deterministic
// function of i alone into a small JSON record (an episode of one strategy, a game). The runner
// plays the pieces not already done, on `threads` inside this process, hands each finished record
// to the `finished` hook on one thread at a time (the ledger writes it, the progress line counts
// it), and returns every record in index order. So a result never depends on the thread count, on
// the order pieces finish in, or on how often the batch was interrupted and resumed.
//
// Started by mpirun (matches/batch/mpi_ranks.h), the same call shares the pieces among the job's
// ranks (matches/batch/batch_ranks.h): a free rank takes the next piece, each rank plays on its own
// threads, and rank 0 alone receives every record, calls `finished` and returns the records.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <vector>

#include <nlohmann/json.hpp>

namespace mslsim {

// Plays piece i. Called concurrently from several threads: it must touch no shared mutable state.
using PlayPiece = std::function<nlohmann::json(std::int64_t index)>;

struct BatchHooks {
  // Called once for every piece played here, in completion order, never two at once. With MPI
  // ranks: on rank 0 only, for every rank's pieces, as each record arrives.
  std::function<void(std::int64_t index, const nlohmann::json& record)> finished;
  // Polled before each piece is started: true stops handing out pieces (SIGINT, SIGTERM); the
  // pieces already running finish (and reach `finished`), the rest stay unplayed. With MPI ranks
  // rank 0 polls it before handing out each piece to any rank; the other ranks do not.
  std::function<bool()> stop_requested;
  // False: a finished record goes to `finished` only and the outcome's records are empty (a
  // record streamed away, not held: the batch keeps a bit a piece, corner_tally.h).
  bool keep_records = true;
};

struct BatchOutcome {
  // Index order; pieces given as already done are included; empty where a piece was not played
  // (the batch was stopped). Empty altogether when the hooks did not keep records.
  std::vector<nlohmann::json> records;
  bool complete = true;     // every piece has a record
  std::int64_t played = 0;  // pieces played by this call
  double wall_s = 0.0;      // wall-clock seconds of this call (timing only)
  // MPI ranks (docs/design.md §5c). `root`: this process holds the records and writes the result,
  // the table and the ledger (rank 0, or no MPI). On another rank `records` is empty.
  int ranks = 1;
  bool root = true;
  // Rank 0, timing only: pieces each rank played in this call, bytes rank 0 sent and received,
  // CPU seconds of the thread that served the other ranks.
  std::vector<std::int64_t> rank_pieces;
  std::int64_t traffic_bytes = 0;
  double service_cpu_s = 0.0;
};

// The outcome's figures for a result's "timing": {"ranks": N}, and with several ranks how the
// pieces were shared and what the sharing cost.
nlohmann::json batch_timing(const BatchOutcome& out);

// `done`: records of pieces finished before (a resumed ledger); they are not played again.
BatchOutcome run_batch(std::int64_t pieces, const PlayPiece& play, int threads,
                       const std::map<std::int64_t, nlohmann::json>& done = {},
                       const BatchHooks& hooks = {});

}  // namespace mslsim
