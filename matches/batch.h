// A batch of independent pieces: the one runner behind `corners`, `sweep` and `tournament`
// (DESIGN §5b ledger, §5c MPI). Piece i (0 <= i < pieces) is played by a deterministic function
// of i alone into a small JSON record (an episode of one strategy, a game). The runner plays the
// pieces not already done, on `threads` inside this process, hands each finished record to the
// `finished` hook on one thread at a time (the ledger writes it, the progress line counts it),
// and returns every record in index order. So a result never depends on the thread count, on the
// order pieces finish in, or on how often the batch was interrupted and resumed.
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
  // Called once for every piece played here, in completion order, never two at once.
  std::function<void(std::int64_t index, const nlohmann::json& record)> finished;
  // Polled before each piece is started: true stops handing out pieces (SIGINT, SIGTERM); the
  // pieces already running finish (and reach `finished`), the rest stay unplayed.
  std::function<bool()> stop_requested;
};

struct BatchOutcome {
  // Index order; pieces given as already done are included; empty where a piece was not played
  // (the batch was stopped).
  std::vector<nlohmann::json> records;
  bool complete = true;    // every piece has a record
  std::int64_t played = 0;  // pieces played by this call
  double wall_s = 0.0;      // wall-clock seconds of this call (timing only)
};

// `done`: records of pieces finished before (a resumed ledger); they are not played again.
BatchOutcome run_batch(std::int64_t pieces, const PlayPiece& play, int threads,
                       const std::map<std::int64_t, nlohmann::json>& done = {}, const BatchHooks& hooks = {});

}  // namespace mslsim
