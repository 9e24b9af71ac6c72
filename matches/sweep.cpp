#include "matches/sweep.h"

#include <algorithm>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace mslsim {

using nlohmann::json;

SweepParam parse_sweep_param(const std::string& text, const Config& base, const std::string& flag) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw InputError(flag + " '" + text + "': expected key=v1,v2,...");
  SweepParam p{text.substr(0, eq), {}};
  std::size_t start = eq + 1;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string v = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    Config trial = base;
    try {
      trial.set(p.key + "=" + v);
    } catch (const InputError& e) {
      throw InputError(flag + " '" + text + "': " + e.what());
    }
    p.values.push_back(trial.value(p.key));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return p;
}

std::vector<std::vector<std::pair<std::string, json>>> sweep_grid(const std::vector<SweepParam>& params) {
  std::vector<std::vector<std::pair<std::string, json>>> grid{{}};
  for (const auto& p : params) {
    std::vector<std::vector<std::pair<std::string, json>>> next;
    for (const auto& row : grid)
      for (const auto& v : p.values) {
        auto r = row;
        r.emplace_back(p.key, v);
        next.push_back(std::move(r));
      }
    grid = std::move(next);
  }
  return grid;
}

json run_sweep(const CornerRequest& base, const std::vector<SweepParam>& params) {
  if (params.empty()) throw InputError("sweep: give at least one --param key=v1,v2,...");
  for (std::size_t i = 0; i < params.size(); ++i)
    for (std::size_t j = i + 1; j < params.size(); ++j)
      if (params[i].key == params[j].key) throw InputError("sweep: --param " + params[i].key + " given twice");
  // Every grid point's corner batch, played as one batch of pieces (row by row in piece order),
  // so that threads, a ledger and MPI ranks see the whole sweep at once.
  const auto points = sweep_grid(params);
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
  std::optional<BatchProgressLine> progress;
  if (base.progress) progress.emplace("sweep", first.back(), base.config.number("corner.progress_interval"));
  BatchHooks hooks;
  if (progress) hooks.finished = [&](std::int64_t, const json&) { progress->count(1); };
  const BatchOutcome out = run_batch(
      first.back(),
      [&](std::int64_t piece) {
        const std::size_t row = row_of(piece);
        return batches[row].play(piece - first[row]);
      },
      base.threads, {}, hooks);

  json rows = json::array();
  double simulated = 0.0;
  std::optional<std::size_t> best;
  double best_rate = -1.0;
  const std::string judged = std::string(agents::to_string(base.strategies.front()));
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::vector<json> records(out.records.begin() + first[i], out.records.begin() + first[i + 1]);
    const json r = batches[i].result(records, 0.0);
    simulated += r["timing"]["simulated_s"].get<double>();
    const double rate = r["strategies"][judged]["success_rate"].get<double>();
    if (rate > best_rate) {  // ties keep the earlier grid point: deterministic
      best_rate = rate;
      best = rows.size();
    }
    rows.push_back({{"params", settings[i]}, {"config_hash", r["config_hash"]}, {"strategies", r["strategies"]},
                    {"paired", r["paired"]}});
  }
  return {{"schema", "mslsim.sweep/1"},
          {"seed", base.seed},
          {"episodes", base.episodes},
          {"config_hash", base.config.hash()},
          {"judged_by", judged},
          {"rows", rows},
          {"best", {{"row", *best}, {"params", rows[*best]["params"]}, {"success_rate", best_rate}}},
          {"timing", {{"wall_s", out.wall_s}, {"simulated_s", simulated}}}};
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
