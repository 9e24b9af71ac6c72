#include "matches/corners/corner_results.h"

#include <algorithm>
#include <map>
#include <optional>
#include <cmath>
#include <set>
#include <tuple>

#include "matches/config/config.h"
#include "matches/config/guarded_json.h"
#include "matches/config/json_schema.h"
#include "matches/corners/corner_selection.h"
#include "matches/corners/situation_summary.h"
#include "matches/match/log_file.h"
#include "matches/statistics.h"
#include "strategy/strategy.h"

namespace mslsim {

using nlohmann::json;

json corner_decision_json(const agents::CornerDecisionRecord& d) {
  json j = {
      {"t", d.t},
      {"at", d.at_setup ? "setup" : "taker"},
      {"chosen", std::string(agents::to_string(d.chosen))},
      {"free_choice", std::string(agents::to_string(d.free_choice))},
      {"push_rank", d.push_rank},
      {"pass_rank", d.pass_rank},
      {"push_soft", d.push_soft},
      {"pass_soft", d.pass_soft},
      {"push_failed", strategy::to_string(static_cast<strategy::PushHardCondition>(d.failed))},
      {"features", corner_features_json(d.features)}};
  if (d.at_setup) {
    j["spot_push"] = {d.spot_push.x, d.spot_push.y};
    j["spot_pass"] = {d.spot_pass.x, d.spot_pass.y};
  }
  return j;
}

json corner_episode_record(const CornerEpisode& r, std::uint64_t seed) {
  json e = {
      {"episode", r.episode},
      {"draw", r.draw},
      {"strategy", std::string(agents::to_string(r.strategy))},
      {"outcome", std::string(to_string(r.outcome))},
      {"time_to_goal_s", r.outcome == CornerOutcome::Goal ? json(r.time_to_goal) : json(nullptr)},
      {"chosen", r.chosen},
      {"situation", r.situation},
      {"simulated_s", r.simulated_s}};
  if (r.decision) e["decision"] = corner_decision_json(*r.decision);
  if (r.trace) e["trace"] = trace_json(*r.trace);
  if (r.outcome == CornerOutcome::Failed) {
    e["failure"] = r.failure;
    e["seed"] = seed;
  }
  return e;
}

json corner_features_json(const agents::CornerFeatures& f) {
  json out = json::object();
  for (const agents::CornerFeatureField& field : agents::corner_feature_fields()) {
    const double v = f.*field.member;
    out[field.name] = std::isfinite(v) ? json(v) : json(nullptr);
  }
  return out;
}

json corner_statistics(const json& episodes, const std::vector<std::string>& strategies) {
  json stats = json::object();
  // strategy -> (episode, draw) -> goal
  std::map<std::string, std::map<std::pair<int, int>, bool>> success;
  for (const auto& name : strategies) {
    std::int64_t n = 0, goals = 0;
    json outcomes = json::object();
    for (int o = 0; o < kCornerOutcomeCount; ++o)
      outcomes[std::string(to_string(static_cast<CornerOutcome>(o)))] = 0;
    std::vector<double> times;
    json chosen = json::object();
    for (const auto& e : episodes) {
      if (e["strategy"] != name) continue;
      ++n;
      const std::string outcome = e["outcome"];
      outcomes[outcome] = outcomes[outcome].get<int>() + 1;
      const bool goal = outcome == "goal";
      success[name][{e["episode"].get<int>(), e.value("draw", 0)}] = goal;
      if (goal) {
        ++goals;
        const json time = e.value("time_to_goal_s", json());
        if (!time.is_number())
          throw InputError("episode " + e["episode"].dump() + " (" + name +
                           "): a goal without a numeric time_to_goal_s");
        times.push_back(time.get<double>());
      }
      if (name == "auto") {
        const std::string c = e.value("chosen", "none");
        chosen[c] = chosen.value(c, 0) + 1;
      }
    }
    const Interval ci = wilson_interval(goals, n);
    json s = {{"episodes", n},
              {"goals", goals},
              {"success_rate", n ? static_cast<double>(goals) / static_cast<double>(n) : 0.0},
              {"ci95", {ci.lo, ci.hi}},
              {"outcomes", outcomes},
              {"time_to_goal_s",
               {{"mean", times.empty() ? json(nullptr) : json(mean(times))},
                {"median", times.empty() ? json(nullptr) : json(median(times))}}}};
    if (name == "auto") s["chosen"] = chosen;
    stats[name] = std::move(s);
  }
  json paired = json::array();
  for (std::size_t i = 0; i < strategies.size(); ++i) {
    for (std::size_t j = i + 1; j < strategies.size(); ++j) {
      PairedTable t;
      for (const auto& [k, a] : success[strategies[i]]) {
        auto it = success[strategies[j]].find(k);
        if (it != success[strategies[j]].end()) t.add(a, it->second);
      }
      const Interval d = t.difference_ci95();
      paired.push_back({{"a", strategies[i]},
                        {"b", strategies[j]},
                        {"both", t.both},
                        {"a_only", t.a_only},
                        {"b_only", t.b_only},
                        {"neither", t.neither},
                        {"mcnemar_p", t.mcnemar_p()},
                        {"difference", t.difference()},
                        {"difference_ci95", {d.lo, d.hi}}});
    }
  }
  return {{"strategies", stats},
          {"paired", paired},
          {"selection", corner_selection(episodes)},
          {"situations", situation_summary(episodes)}};
}

json read_corners_result(const std::string& path) {
  const std::string source = "result file '" + path + "'";
  const std::optional<std::string> text = read_whole_file(path);
  if (!text) throw InputError(source + ": cannot be read");
  json doc = read_guarded_json(*text, source);
  if (!doc.is_object() || !doc.contains("schema") || doc["schema"] != "mslsim.corners/1")
    throw InputError(source + ": not a corners result (mslsim.corners/1)");
  if (const auto bad = embedded_json_schema("corners").violation(doc))
    throw InputError(source + ": not a valid mslsim.corners/1 result: " + *bad);
  return doc;
}

json merge_corner_results(const std::vector<json>& shards) {
  if (shards.empty()) throw InputError("merge: no results given");
  const json& first = shards.front();
  for (const auto& s : shards) {
    if (!s.contains("schema") || s["schema"] != "mslsim.corners/1")
      throw InputError("merge: a result is not mslsim.corners/1");
    for (const char* key : {"shard", "strategy_order", "timing"})
      if (!s.contains(key))
        throw InputError(std::string("merge: a result without \"") + key +
                         "\": not a shard of a corners run");
    for (const char* key :
         {"seed", "episodes", "config_hash", "home", "away", "teams", "strategy_order"})
      if (s.value(key, json()) != first.value(key, json()))
        throw InputError(std::string("merge: the results differ in \"") + key +
                         "\": not shards of the same work");
    if (s.value("draws", 1) != first.value("draws", 1))
      throw InputError("merge: the results differ in \"draws\": not shards of the same work");
    if (s["shard"]["count"] != first["shard"]["count"])
      throw InputError("merge: shard counts differ");
    if (!s.contains("episode_results"))
      throw InputError(
          "merge: a result without episode_results (corners --no-episodes) cannot be "
          "merged; its episodes are in its ledger or table");
  }
  std::vector<json> all;
  std::set<int> indices;
  for (const auto& s : shards) {
    if (!indices.insert(s["shard"]["index"].get<int>()).second)
      throw InputError("merge: shard " + s["shard"]["index"].dump() + " given twice");
    for (const auto& e : s["episode_results"]) all.push_back(e);
  }
  if (static_cast<int>(indices.size()) != first["shard"]["count"].get<int>())
    throw InputError("merge: " + std::to_string(indices.size()) + " of " +
                     first["shard"]["count"].dump() + " shards given");
  // The unsharded order: by episode, then draw, then the strategy order.
  const auto order = first["strategy_order"].get<std::vector<std::string>>();
  auto rank = [&](const json& e) {
    const auto it = std::find(order.begin(), order.end(), e["strategy"].get<std::string>());
    return std::tuple(e["episode"].get<int>(), e.value("draw", 0), it - order.begin());
  };
  std::sort(all.begin(), all.end(),
            [&](const json& a, const json& b) { return rank(a) < rank(b); });
  json episodes = all;
  json stats = corner_statistics(episodes, order);
  double wall = 0.0, simulated = 0.0;
  for (const auto& s : shards) {
    wall += s["timing"].value("wall_s", 0.0);
    simulated += s["timing"].value("simulated_s", 0.0);
  }
  json out = first;
  out["shard"] = {{"index", 1}, {"count", 1}};
  out["strategies"] = stats["strategies"];
  out["paired"] = stats["paired"];
  out["selection"] = stats["selection"];
  if (first.contains("situations")) out["situations"] = stats["situations"];
  out["episode_results"] = episodes;
  out["timing"] = {{"wall_s", wall}, {"simulated_s", simulated}, {"merged_shards", shards.size()}};
  return out;
}

}  // namespace mslsim
