// `mslsim sweep` (mslsim.sweep/1): a grid over configuration keys (param_grid.h; a key
// may be one team's, home.agents.K), each setting played on the same paired corner episodes,
// with the best setting named.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "matches/corners/corner_benchmark.h"
#include "matches/config/param_grid.h"

namespace mslsim {

// Runs `base` (its config, seed, episodes, strategies, teams, threads) once per grid point.
// InputError for no parameter or a key given twice. With a ledger (--ledger, --resume) it is
// resumable; a stop request throws BatchStopped. On an MPI rank other than 0: null.
nlohmann::json run_sweep(const CornerRequest& base, const std::vector<GridParam>& params,
                         const LedgerOptions* ledger = nullptr);

std::string sweep_table(const nlohmann::json& result);

}  // namespace mslsim
