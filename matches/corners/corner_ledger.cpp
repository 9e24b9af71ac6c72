#include "matches/corners/corner_ledger.h"

#include "matches/config/team_file.h"

namespace mslsim {

using nlohmann::json;

namespace {

// Everything but the shard and the grid: the teams block of the results (name, origin, extends,
// each team's config_hash) and the run's config_hash (the world and both teams' resolved agents.*).
json batch_identity(const std::string& command, const CornerRequest& r, const TeamSpec& home,
                    const TeamSpec& away) {
  std::vector<std::string> strategies;
  for (auto s : r.strategies) strategies.emplace_back(agents::to_string(s));
  json id = {{"command", command},
             {"seed", r.seed},
             {"episodes", r.episodes},
             {"draws", r.draws},
             {"strategies", strategies},
             {"teams", teams_json(home, away)},
             {"config_hash", run_config_hash(r.config, home, away)}};
  id.update(binary_identity());
  return id;
}

std::vector<LedgerColumn> episode_columns() {
  return {{"episode", "INTEGER", "/episode"},
          {"draw", "INTEGER", "/draw"},
          {"strategy", "TEXT", "/strategy"},
          {"outcome", "TEXT", "/outcome"},
          {"time_to_goal_s", "REAL", "/time_to_goal_s"},
          {"chosen", "TEXT", "/chosen"},
          {"failure", "TEXT", "/failure"},
          {"simulated_s", "REAL", "/simulated_s"},
          {"push_failed", "TEXT", "/decision/push_failed"},
          {"features", "TEXT", "/decision/features"}};
}

}  // namespace

json corner_identity(const CornerBatch& batch) {
  const CornerRequest& request = batch.request();
  json id = batch_identity("corners", request, batch.teams().home, batch.teams().away);
  id["shard"] = std::to_string(request.shard.index) + "/" + std::to_string(request.shard.count);
  // --no-episodes stores a result without the episode lists: not the same run's result.
  if (!request.episode_results) id["episode_results"] = false;
  return id;
}

json sweep_identity(const CornerRequest& base, const std::vector<GridParam>& params) {
  json id = batch_identity("sweep", base, load_team(base.home, base.config, TeamScope::Home),
                           load_team(base.away, base.config, TeamScope::Away));
  json grid = json::array();
  for (const auto& p : params) grid.push_back({{"key", p.key}, {"values", p.values}});
  id["params"] = grid;
  return id;
}

LedgerTable corner_episode_table() { return {"episodes", episode_columns()}; }

LedgerTable sweep_episode_table() {
  std::vector<LedgerColumn> columns{{"row", "INTEGER", "/row"}, {"params", "TEXT", "/params"}};
  for (auto& c : episode_columns()) columns.push_back(std::move(c));
  return {"episodes", columns};
}

}  // namespace mslsim
