#include "matches/corner_ledger.h"

#include "matches/team_file.h"

namespace mslsim {

using nlohmann::json;

namespace {

json team_identity(const std::string& name, const Config& config) {
  return {{"name", name}, {"config_hash", load_team(name, config).config.hash()}};
}

json batch_identity(const std::string& command, const CornerRequest& r) {
  std::vector<std::string> strategies;
  for (auto s : r.strategies) strategies.emplace_back(agents::to_string(s));
  json id = {{"command", command},
             {"seed", r.seed},
             {"episodes", r.episodes},
             {"strategies", strategies},
             {"teams", {{"home", team_identity(r.home, r.config)}, {"away", team_identity(r.away, r.config)}}},
             {"config_hash", r.config.hash()}};
  id.update(binary_identity());
  return id;
}

std::vector<LedgerColumn> episode_columns() {
  return {{"episode", "INTEGER", "/episode"},     {"strategy", "TEXT", "/strategy"},
          {"outcome", "TEXT", "/outcome"},        {"time_to_goal_s", "REAL", "/time_to_goal_s"},
          {"chosen", "TEXT", "/chosen"},          {"failure", "TEXT", "/failure"},
          {"simulated_s", "REAL", "/simulated_s"}};
}

}  // namespace

json corner_identity(const CornerRequest& request) {
  json id = batch_identity("corners", request);
  id["shard"] = std::to_string(request.shard.index) + "/" + std::to_string(request.shard.count);
  return id;
}

json sweep_identity(const CornerRequest& base, const std::vector<SweepParam>& params) {
  json id = batch_identity("sweep", base);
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
