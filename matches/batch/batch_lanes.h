// Inside one process of a batch (matches/batch/batch.h): lanes, one a thread, each taking the next
// piece from a source, playing it and handing its record back, until the source has none. The
// source is the batch's own dispenser (one process, or rank 0) or what rank 0 handed this rank.
#pragma once

#include <cstdint>
#include <exception>
#include <map>
#include <mutex>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "matches/batch/batch.h"

namespace mslsim {

class PieceSource {
 public:
  virtual ~PieceSource() = default;
  // The next piece to play; nothing once no piece is left for this lane (it may wait for one).
  virtual std::optional<std::int64_t> next() = 0;
  // Piece i's record, from the lane that played it.
  virtual void deliver(std::int64_t i, nlohmann::json record) = 0;
  // A lane failed (its piece or the delivery threw): hand out no more pieces.
  virtual void fail(std::exception_ptr error) = 0;
};

// The lanes a process runs for `threads`: no more than the threads TBB will give it (an MPI rank
// bound to one core gets one), so that a rank asks for no more pieces than it plays.
int lane_count(int threads);

// Plays pieces from `source` on lane_count(threads) lanes until it has none. A lane whose piece
// throws tells the source (fail) and stops; the first such exception is rethrown once every lane
// has stopped.
void play_lanes(int threads, const PlayPiece& play, PieceSource& source);

// The pieces of one batch not yet done, handed out one by one (or a few at a time to a rank), and
// the records coming back, each handed to the `finished` hook on one thread at a time.
class PieceDispenser final : public PieceSource {
 public:
  PieceDispenser(std::int64_t pieces, const std::map<std::int64_t, nlohmann::json>& done,
                 const BatchHooks& hooks, int ranks);
  std::optional<std::int64_t> next() override;
  // Up to n pieces; fewer once none is left, a stop was requested or the batch failed.
  std::vector<std::int64_t> take(std::int64_t n);
  bool more();  // pieces may still be handed out
  void deliver(std::int64_t i, nlohmann::json record) override { deliver(i, std::move(record), 0); }
  void deliver(std::int64_t i, nlohmann::json record, int rank);
  void fail(std::exception_ptr error) override;
  // The records (index order), completeness and counts; call once every lane has stopped.
  BatchOutcome finish();

 private:
  // The first piece at or after next_ not given as done, or pieces_ (under hand_out_).
  std::int64_t first_to_play();

  const BatchHooks& hooks_;
  const std::int64_t pieces_;
  // Pieces are handed out in index order: the next candidate and the pieces given as done (a
  // bit a piece, not an index queue: a streamed batch's memory stays flat in its length).
  std::mutex hand_out_;  // next_, stopped_, failed_
  std::int64_t next_ = 0;
  std::vector<bool> given_done_;
  bool stopped_ = false, failed_ = false;
  std::mutex finished_;  // the hook, records_, have_, counts
  // Each piece's record when the hooks keep them (index order); else only a bit a piece: done.
  std::vector<nlohmann::json> records_;
  std::vector<bool> have_;
  std::vector<std::int64_t> rank_pieces_;
  std::int64_t played_ = 0;
};

}  // namespace mslsim
