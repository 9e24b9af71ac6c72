// A batch (matches/batch/batch.h) shared among the ranks of a job (docs/design.md §5c), over a
// RankLink.
//
// Rank 0 holds the dispenser of every piece not done. It plays pieces on its own lanes like a
// single process, and one service thread answers the other ranks: each worker rank reports its
// finished records and how many pieces it can take, rank 0 hands each record to `finished` (the
// progress line, the ledger) as it arrives and answers with the next pieces. A worker keeps
// short pieces in reserve (worth a few round trips), so that its lanes never wait for an answer;
// a free rank takes the next piece. A worker with nothing left says goodbye and waits
// until rank 0 closes the batch, once every rank has said goodbye: batches never overlap. Rank 0
// returns every record in index order, so the result is the single process's for any number of
// ranks; the other ranks return none.
//
// Nobody spins: the service thread sleeps between polls (backing off while nothing arrives), a
// worker's link thread sleeps until a lane needs it. A worker reports at least every heartbeat,
// so a rank that stops speaking (it died under a launcher that does not end the job, or hangs)
// fails the batch, named, after `silence_s`; under mpirun a rank that dies ends the whole job at
// once (mpirun names it). What finished before is in the ledger: `--resume` completes the run.
#pragma once

#include <cstdint>
#include <map>

#include <nlohmann/json.hpp>

#include "matches/batch/batch.h"
#include "matches/batch/rank_link.h"

namespace mslsim {

struct RankTimes {
  double heartbeat_s = 10.0;  // a worker with nothing to report says so this often
  double silence_s = 120.0;   // a rank not heard from for this long fails the batch
  double poll_min_s = 50e-6;  // the first sleep between polls after a message ...
  double poll_max_s =
      2e-3;  // ... doubling up to this while nothing arrives (a reserve piece hides it)
  // A worker keeps this much work queued beyond its running pieces, reckoned at its pieces' mean
  // time, so that its lanes never wait for rank 0's answer (a round trip of up to twice
  // poll_max_s)...
  double reserve_s = 0.05;
  double reserve_below_s =
      1.0;  // ... while its pieces take less than this (a long game queued would delay the end)
  int reserve_max_per_lane = 32;  // and never more pieces than this per lane
  double closing_poll_s = 0.01;  // a worker's longest sleep while it waits for the others to finish
};

// The batch on this rank of `link`: rank 0 returns the records (root true), any other rank
// returns root false and no records. A worker's failure is rethrown on rank 0 naming the rank
// and its host (an InputError stays one).
BatchOutcome run_batch_ranks(RankLink& link, std::int64_t pieces, const PlayPiece& play,
                             int threads, const std::map<std::int64_t, nlohmann::json>& done,
                             const BatchHooks& hooks, const RankTimes& times = {});

}  // namespace mslsim
