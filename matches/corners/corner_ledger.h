// What a corner batch and a sweep keep in their ledger (docs/ledger.md): the identity that a
// resume must match, and the `episodes` table a user can query with sqlite3.
#pragma once

#include <vector>

#include <nlohmann/json.hpp>

#include "matches/corners/corner_benchmark.h"
#include "matches/batch/ledger.h"
#include "matches/corners/sweep.h"

namespace mslsim {

// Everything that changes a corner batch's result: the command, seed, episodes, strategies,
// both teams (the results' teams block: name, origin, extends, config_hash), the run's
// config_hash (the world and both teams' resolved agents.*: every --config and --set, no
// display-only key), the shard and the binary. Not --threads, --quiet, --json, --log-dir, nor
// the MPI ranks: they do not change the result.
nlohmann::json corner_identity(const CornerBatch& batch);
// A sweep's: the same for its base batch (no shard) and every --param with its values.
nlohmann::json sweep_identity(const CornerRequest& base, const std::vector<GridParam>& params);

// episodes(episode INTEGER, draw INTEGER, strategy TEXT, outcome TEXT, time_to_goal_s REAL,
// chosen TEXT, failure TEXT, simulated_s REAL, push_failed TEXT, features TEXT (the decision's
// features as JSON), piece INTEGER PRIMARY KEY): one row a played corner episode.
LedgerTable corner_episode_table();
// The sweep's episodes table: the same with the grid point first, row INTEGER (0-based, the
// result's "rows" order) and params TEXT (its JSON object of key: value).
LedgerTable sweep_episode_table();

}  // namespace mslsim
