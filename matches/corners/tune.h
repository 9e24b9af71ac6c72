// `mslsim tune` (mslsim.tune/1, docs/tune.md): configuration keys searched together by a
// derivative-free optimiser (NLopt's DIRECT-L), every evaluation the corner batch of one
// strategy on the same paired situations (one seed and episode count: common random numbers),
// maximising that strategy's goals. The defaults' batch is played first ("start"); with a
// validation seed, start and the best point are played again on unseen situations and paired
// (McNemar). With a ledger every finished evaluation is kept, so a killed tune resumes to the
// same result.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "matches/batch/batch_ledger.h"
#include "matches/corners/corner_request.h"
#include "matches/corners/tune_space.h"

namespace mslsim {

struct TuneRequest {
  // Config, seed, episodes, the one strategy judged (strategies.front()), teams, threads,
  // progress. No shard or logs.
  CornerRequest base;
  std::vector<TuneParam> params;
  int evaluations = 30;                        // the optimiser's budget (start not counted)
  std::optional<std::uint64_t> validate_seed;  // --validate-seed
};

// The search and its result (mslsim.tune/1). InputError for bad parameters, a budget below 1,
// more than one strategy, MPI ranks, or a refused ledger; BatchStopped when a ledger's stop
// request ends it (every finished evaluation recorded).
nlohmann::json run_tune(const TuneRequest& request, const LedgerOptions* ledger = nullptr);

// The terminal summary: start, each evaluation, the best, the validation.
std::string tune_table(const nlohmann::json& result);

// The ledger's identity (everything that changes the result) and its `evaluations` table:
// evaluations(kind TEXT, evaluation INTEGER, seed INTEGER, params TEXT, goals INTEGER,
// episodes INTEGER, refused TEXT, piece INTEGER PRIMARY KEY).
nlohmann::json tune_identity(const TuneRequest& request);
LedgerTable tune_evaluation_table();

}  // namespace mslsim
