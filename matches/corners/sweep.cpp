#include "matches/corners/sweep.h"

#include <algorithm>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "matches/batch/batch_ledger.h"
#include "matches/corners/corner_ledger.h"
#include "matches/corners/corner_table.h"
#include "matches/corners/sweep_best.h"
#include "matches/p_value_text.h"
#include "matches/config/team_file.h"
#include "matches/version.h"

namespace mslsim {

using nlohmann::json;

namespace {

json sweep_result(const CornerRequest& base, const std::vector<GridPoint>& points,
                  const std::vector<CornerBatch>& batches, const std::vector<json>& settings,
                  const std::vector<std::int64_t>& first, const std::vector<json>& all,
                  double wall_s) {
  json rows = json::array();
  double simulated = 0.0;
  std::vector<EpisodeGoals> goals;  // per row, the judged strategy's
  const std::string judged = std::string(agents::to_string(base.strategies.front()));
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::vector<json> records(all.begin() + first[i], all.begin() + first[i + 1]);
    const json r = batches[i].result(records, 0.0);
    simulated += r["timing"]["simulated_s"].get<double>();
    goals.emplace_back();
    for (const auto& e : records)
      if (e["strategy"] == judged)
        goals.back()[{e["episode"].get<int>(), e.value("draw", 0)}] = e["outcome"] == "goal";
    rows.push_back({{"params", settings[i]},
                    {"config_hash", r["config_hash"]},
                    {"teams", r["teams"]},
                    {"strategies", r["strategies"]},
                    {"paired", r["paired"]},
                    {"selection", r["selection"]}});
  }
  // The best by the judged strategy's success rate, ties named, every row paired against it.
  const SweepBest best = sweep_best(goals);
  for (std::size_t i = 0; i < rows.size(); ++i) rows[i]["against_best"] = best.against_best[i];
  const auto differ = same_rates_other_choices(rows);
  for (std::size_t i = 0; i < rows.size(); ++i) rows[i]["choices_differ_from"] = differ[i];
  json best_json = best.best;
  if (!best_json["row"].is_null())
    best_json["params"] = rows[best_json["row"].get<std::size_t>()]["params"];
  const TeamSpec home = load_team(base.home, base.config, TeamScope::Home);
  const TeamSpec away = load_team(base.away, base.config, TeamScope::Away);
  return {{"schema", "mslsim.sweep/1"},
          {"version", std::string(mslsim_version())},
          {"configuration", run_configuration_json(base.config, home, away)},
          {"seed", base.seed},
          {"episodes", base.episodes},
          {"draws", base.draws},
          {"config_hash", run_config_hash(base.config, home, away)},
          {"teams", teams_json(home, away)},  // the base's; each row names its own
          {"judged_by", judged},
          {"rows", rows},
          {"best", best_json},
          {"timing", {{"wall_s", wall_s}, {"simulated_s", simulated}}}};
}

}  // namespace

json run_sweep(const CornerRequest& base, const std::vector<GridParam>& params,
               const LedgerOptions* ledger) {
  if (params.empty()) throw InputError("sweep: give at least one --param key=v1,v2,...");
  for (std::size_t i = 0; i < params.size(); ++i)
    for (std::size_t j = i + 1; j < params.size(); ++j)
      if (params[i].key == params[j].key)
        throw InputError("sweep: --param " + params[i].key + " given twice");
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
    try {  // a point that breaks a relation between keys is refused before the batch starts
      batches.emplace_back(req);
    } catch (const InputError& e) {
      throw InputError("sweep grid point " + grid_point_label(point) + ": " + e.what());
    }
    settings.push_back(std::move(row));
    first.push_back(first.back() + batches.back().pieces());
  }
  const auto row_of = [&](std::int64_t piece) {
    return static_cast<std::size_t>(std::upper_bound(first.begin(), first.end(), piece) -
                                    first.begin() - 1);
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
  const RecordedBatch run{
      first.back(),
      play,
      base.threads,
      result,
      base.progress ? "sweep" : "",
      base.config.number("corner.progress_interval"),
      "episodes",
      corner_batch_detail(batches.empty() ? 0 : batches.front().situations(),
                          static_cast<std::int64_t>(base.strategies.size()),
                          static_cast<std::int64_t>(batches.size()), base.draws),
      {},
      {}};
  if (!ledger) return run_recorded_batch(run);
  return run_recorded_batch(run, ledger, sweep_identity(base, params), sweep_episode_table());
}

std::string sweep_table(const json& result) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(3) << corner_sides_line(result);
  const std::string judged = result["judged_by"];
  const json& best = result["best"];
  const auto tied = [&](std::size_t i) {
    for (const auto& r : best["tied_rows"])
      if (r.get<std::size_t>() == i) return true;
    return false;
  };
  for (std::size_t i = 0; i < result["rows"].size(); ++i) {
    const json& row = result["rows"][i];
    std::ostringstream line;
    line << std::fixed << std::setprecision(3);
    // '*' the best, '=' a row tied with it.
    line << (best["row"] == i ? "* " : tied(i) ? "= " : "  ");
    for (const auto& [k, v] : row["params"].items()) line << k << "=" << v.dump() << "  ";
    for (const auto& [name, s] : row["strategies"].items()) {
      line << name << " " << s["success_rate"].get<double>() << " [" << s["ci95"][0].get<double>()
           << ", " << s["ci95"][1].get<double>() << "]  ";
      if (const std::string chose = choices_text(s); !chose.empty())
        line << "(chose " << chose << ")  ";
    }
    if (best["row"] != i && row.contains("against_best"))
      line << "vs best: McNemar p "
           << p_value_phrase(row["against_best"]["mcnemar_p"].get<double>()) << "  ";
    if (row.contains("choices_differ_from") && !row["choices_differ_from"].empty())
      line << "(tie, choices differ)";
    std::string text = line.str();
    text.erase(text.find_last_not_of(' ') + 1);
    o << text << "\n";
  }
  for (const auto& row : result["rows"])
    if (row.contains("choices_differ_from") && !row["choices_differ_from"].empty()) {
      o << "(tie, choices differ): the same goal counts on the same episodes as another row, but "
           "the choices differ\n";
      break;
    }
  if (best["row"].is_null()) {
    o << "best: none (no grid point)\n";
  } else if (best["tie"].get<bool>()) {
    o << "best (by " << judged << " success rate): a tie of " << best["tied_rows"].size()
      << " rows ('*' and '='), " << best["params"].dump() << " first\n";
  } else {
    o << "best (by " << judged << " success rate): " << best["params"].dump() << "\n";
  }
  return o.str();
}

}  // namespace mslsim
