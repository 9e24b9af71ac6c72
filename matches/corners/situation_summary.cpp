#include "matches/corners/situation_summary.h"

#include <map>
#include <set>
#include <string>

namespace mslsim {

using nlohmann::json;

json situation_summary(const json& episodes) {
  struct Situation {
    json features;
    int features_draw = 0;
    std::map<std::string, int> goals;
    std::set<int> draws;
  };
  std::map<int, Situation> by_episode;
  for (const auto& e : episodes) {
    Situation& s = by_episode[e.at("episode").get<int>()];
    const int draw = e.value("draw", 0);
    s.draws.insert(draw);
    int& goals = s.goals[e.at("strategy").get<std::string>()];
    goals += e.at("outcome") == "goal";
    const bool decided = e.contains("decision") && e["decision"].contains("features");
    if (decided && (s.features.is_null() || draw < s.features_draw)) {
      s.features = e["decision"]["features"];
      s.features_draw = draw;
    }
  }
  json out = json::array();
  for (const auto& [k, s] : by_episode) {
    json goals = json::object();
    for (const auto& [name, g] : s.goals) goals[name] = g;
    out.push_back({{"episode", k},
                   {"features", s.features},
                   {"goals", goals},
                   {"draws", static_cast<int>(s.draws.size())}});
  }
  return out;
}

}  // namespace mslsim
