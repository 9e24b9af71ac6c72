#include "matches/corners/corner_training_set.h"

#include <algorithm>
#include <limits>
#include <map>

#include "agents/corner_features.h"
#include "matches/config/config.h"
#include "matches/config/json_schema.h"

namespace mslsim {

using nlohmann::json;

namespace {

struct Play {
  std::vector<double> x;
  bool goal = false;
};

std::vector<double> features_of(const json& episode, const std::vector<std::string>& names,
                                const std::string& label) {
  const json* f = nullptr;
  if (episode.contains("decision") && episode["decision"].is_object() &&
      episode["decision"].contains("features") && episode["decision"]["features"].is_object())
    f = &episode["decision"]["features"];
  if (!f)
    throw InputError(label + ": episode " + episode.value("episode", json(-1)).dump() +
                     " has no decision-time features (a result of a binary before them?)");
  std::vector<double> x;
  for (const std::string& name : names) {
    if (!f->contains(name))
      throw InputError(label + ": episode " + episode.value("episode", json(-1)).dump() +
                       " lacks feature '" + name + "'");
    const json& v = (*f)[name];
    if (!v.is_null() && !v.is_number())
      throw InputError(label + ": feature '" + name + "' is not a number: " + v.dump());
    x.push_back(v.is_null() ? std::numeric_limits<double>::quiet_NaN() : v.get<double>());
  }
  return x;
}

}  // namespace

TrainingSet corner_training_set(const std::vector<NamedResult>& results) {
  TrainingSet set;
  for (const auto& field : agents::corner_feature_fields()) set.features.push_back(field.name);
  for (const NamedResult& r : results) {
    const std::string label = "result file '" + r.path + "'";
    const json& doc = r.result;
    if (!doc.is_object() || !doc.contains("schema") || doc["schema"] != "mslsim.corners/1")
      throw InputError(label + ": not a corners result (mslsim.corners/1)");
    if (const auto bad = schema_violation(doc, *schema_for_result("mslsim.corners/1")))
      throw InputError(label + ": not a valid mslsim.corners/1 result: " + *bad);
    if (!doc.contains("episode_results") || !doc["episode_results"].is_array())
      throw InputError(label + ": no episode_results[]");
    // (episode, draw) -> strategy -> the play
    std::map<std::pair<int, int>, std::map<std::string, Play>> plays;
    bool push = false, handle = false;
    for (const json& e : doc["episode_results"]) {
      const std::string strategy = e.value("strategy", "");
      if (e.value("outcome", "") == "failed") continue;  // never played: nothing to learn
      Play p;
      p.goal = e.value("outcome", "") == "goal";
      if (strategy == "push" || strategy == "handle") {
        p.x = features_of(e, set.features, label);
        (strategy == "push" ? push : handle) = true;
      }
      plays[{e.value("episode", 0), e.value("draw", 0)}][strategy] = std::move(p);
    }
    if (!push || !handle)
      throw InputError(label +
                       ": learning needs both forced plays (--strategy push,handle[,auto])");
    std::map<int, int> situation;  // episode -> its number
    const std::size_t before = set.units.size();
    for (auto& [key, by] : plays) {
      if (!by.contains("push") || !by.contains("handle")) continue;
      TrainingUnit u;
      const auto [it, added] = situation.try_emplace(key.first, set.situations);
      set.situations += added ? 1 : 0;
      u.situation = it->second;
      u.draw = key.second;
      u.push_x = std::move(by["push"].x);
      u.handle_x = std::move(by["handle"].x);
      u.push_goal = by["push"].goal;
      u.handle_goal = by["handle"].goal;
      if (by.contains("auto")) u.auto_goal = by["auto"].goal;
      set.units.push_back(std::move(u));
    }
    set.inputs.push_back({{"path", r.path},
                          {"seed", doc.value("seed", json(nullptr))},
                          {"episodes", doc.value("episodes", json(nullptr))},
                          {"draws", doc.value("draws", json(1))},
                          {"config_hash", doc.value("config_hash", json(nullptr))},
                          {"decide", doc.value("decide", json(nullptr))},
                          {"home", doc.contains("home") ? doc["home"] : json(nullptr)},
                          {"units", static_cast<std::int64_t>(set.units.size() - before)}});
  }
  if (set.units.empty()) throw InputError("learn: no episode with both forced plays to learn from");
  return set;
}

}  // namespace mslsim
