#include "matches/sweep.h"

#include <algorithm>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "matches/batch_ledger.h"
#include "matches/corner_ledger.h"
#include "matches/team_file.h"

namespace mslsim {

using nlohmann::json;

namespace {

json sweep_result(const CornerRequest& base, const std::vector<GridPoint>& points, const std::vector<CornerBatch>& batches,
                  const std::vector<json>& settings, const std::vector<std::int64_t>& first,
                  const std::vector<json>& all, double wall_s) {
  json rows = json::array();
  double simulated = 0.0;
  std::optional<std::size_t> best;
  double best_rate = -1.0;
  const std::string judged = std::string(agents::to_string(base.strategies.front()));
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::vector<json> records(all.begin() + first[i], all.begin() + first[i + 1]);
    const json r = batches[i].result(records, 0.0);
    simulated += r["timing"]["simulated_s"].get<double>();
    const double rate = r["strategies"][judged]["success_rate"].get<double>();
    if (rate > best_rate) {  // ties keep the earlier grid point: deterministic
      best_rate = rate;
      best = rows.size();
    }
    rows.push_back({{"params", settings[i]}, {"config_hash", r["config_hash"]}, {"teams", r["teams"]},
                    {"strategies", r["strategies"]}, {"paired", r["paired"]}, {"selection", r["selection"]}});
  }
  const TeamSpec home = load_team(base.home, base.config, TeamScope::Home);
  const TeamSpec away = load_team(base.away, base.config, TeamScope::Away);
  return {{"schema", "mslsim.sweep/1"},
          {"seed", base.seed},
          {"episodes", base.episodes},
          {"config_hash", run_config_hash(base.config, home, away)},
          {"teams", teams_json(home, away)},  // the base's; each row names its own
          {"judged_by", judged},
          {"rows", rows},
          {"best", {{"row", *best}, {"params", rows[*best]["params"]}, {"success_rate", best_rate}}},
          {"timing", {{"wall_s", wall_s}, {"simulated_s", simulated}}}};
}

}  // namespace

json run_sweep(const CornerRequest& base, const std::vector<GridParam>& params, const LedgerOptions* ledger) {
  if (params.empty()) throw InputError("sweep: give at least one --param key=v1,v2,...");
  for (std::size_t i = 0; i < params.size(); ++i)
    for (std::size_t j = i + 1; j < params.size(); ++j)
      if (params[i].key == params[j].key) throw InputError("sweep: --param " + params[i].key + " given twice");
  // Every grid point's corner batch, played as one batch of pieces (row by row in piece order),
  // so that threads, a ledger and MPI ranks see the whole sweep at once.
  const auto points = grid_points(params);
  std::vector<CornerBatch> batches;
  std::vector<json> settings;
  std::vector<std::int64_t> first{0};  // the first piece of each row
  for (const auto& point : points) {
    CornerRequest req = base;
    req.progress = false;
    json row = json::object();
    for (const auto& [key, value] : point) {
      req.config.set_value(key, value, "--param");
      row[key] = value;
    }
    batches.emplace_back(req);
    settings.push_back(std::move(row));
    first.push_back(first.back() + batches.back().pieces());
  }
  const auto row_of = [&](std::int64_t piece) {
    return static_cast<std::size_t>(std::upper_bound(first.begin(), first.end(), piece) - first.begin() - 1);
  };
  // A piece's record also names its grid point, for the ledger's episodes table.
  const auto play = [&](std::int64_t piece) {
    const std::size_t row = row_of(piece);
    json record = batches[row].play(piece - first[row]);
    record["row"] = row;
    record["params"] = settings[row];
    return record;
  };
  const auto result = [&](const std::vector<json>& records, const BatchPace& pace) {
    return sweep_result(base, points, batches, settings, first, records, pace.wall_s);
  };
  const RecordedBatch run{first.back(), play, base.threads, result, base.progress ? "sweep" : "",
                          base.config.number("corner.progress_interval"), "episodes"};
  if (!ledger) return run_recorded_batch(run);
  return run_recorded_batch(run, ledger, sweep_identity(base, params), sweep_episode_table());
}

std::string sweep_table(const json& result) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(3);
  const std::string judged = result["judged_by"];
  for (std::size_t i = 0; i < result["rows"].size(); ++i) {
    const json& row = result["rows"][i];
    o << (i == result["best"]["row"].get<std::size_t>() ? "* " : "  ");
    for (const auto& [k, v] : row["params"].items()) o << k << "=" << v.dump() << "  ";
    for (const auto& [name, s] : row["strategies"].items())
      o << name << " " << s["success_rate"].get<double>() << " [" << s["ci95"][0].get<double>() << ", "
        << s["ci95"][1].get<double>() << "]  ";
    o << "\n";
  }
  o << "best (by " << judged << " success rate): " << result["best"]["params"].dump() << "\n";
  return o.str();
}

}  // namespace mslsim
