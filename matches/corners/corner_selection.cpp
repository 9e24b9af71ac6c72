#include "matches/corners/corner_selection.h"

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "matches/corners/ev_oracle.h"
#include "matches/statistics.h"

namespace mslsim {

using nlohmann::json;

namespace {

// One episode under the three strategies.
struct Paired {
  const json* push = nullptr;
  const json* handle = nullptr;
  const json* automatic = nullptr;
  bool complete() const { return push && handle && automatic; }
};

bool goal(const json* e) { return e->at("outcome") == "goal"; }

// The play auto took: "push" or "pass" (ball handling), "none" when no decision was made.
std::string chosen(const json& e) {
  if (e.contains("decision")) return e["decision"]["chosen"].get<std::string>();
  return e.value("chosen", "none");
}

json interval_json(const Interval& i) { return json::array({i.lo, i.hi}); }

}  // namespace

json corner_selection(const json& episodes) {
  std::map<std::pair<int, int>, Paired> by_episode;  // (episode, draw)
  for (const auto& e : episodes) {
    Paired& p = by_episode[{e.at("episode").get<int>(), e.value("draw", 0)}];
    const std::string s = e.at("strategy");
    (s == "push" ? p.push : s == "handle" ? p.handle : p.automatic) = &e;
  }
  std::int64_t n = 0, oracle = 0, push_goals = 0, handle_goals = 0, auto_goals = 0;
  PairedTable regret;                        // oracle against auto
  PairedTable against_push, against_handle;  // auto against each forced play
  std::int64_t equals_chosen = 0, free_compared = 0, free_agrees = 0;
  json mismatches = json::array();
  json by_choice = json::object();
  std::vector<DrawOutcome> draws;
  for (const auto& [key, p] : by_episode) {
    if (!p.complete()) continue;
    const int k = key.first;
    ++n;
    const bool gp = goal(p.push), gh = goal(p.handle), ga = goal(p.automatic);
    const bool go = gp || gh;
    oracle += go;
    push_goals += gp;
    handle_goals += gh;
    auto_goals += ga;
    regret.add(go, ga);
    against_push.add(ga, gp);
    against_handle.add(ga, gh);
    const std::string c = chosen(*p.automatic);
    draws.push_back({k, key.second, gp, gh, ga, c});
    json& row = by_choice[c];
    if (row.is_null())
      row = {{"episodes", 0}, {"auto_goals", 0}, {"push_goals", 0}, {"handle_goals", 0}};
    row["episodes"] = row["episodes"].get<int>() + 1;
    row["auto_goals"] = row["auto_goals"].get<int>() + ga;
    row["push_goals"] = row["push_goals"].get<int>() + gp;
    row["handle_goals"] = row["handle_goals"].get<int>() + gh;
    // Auto plays the forced play it chose: the same outcome.
    const json* forced = c == "push" ? p.push : c == "pass" ? p.handle : nullptr;
    if (forced && forced->at("outcome") == p.automatic->at("outcome"))
      ++equals_chosen;
    else
      mismatches.push_back(k);
    // Up to the decision the three play alike: each forced play's free choice is auto's.
    for (const json* f : {p.push, p.handle}) {
      if (!f->contains("decision") || !p.automatic->contains("decision")) continue;
      ++free_compared;
      free_agrees += (*f)["decision"]["free_choice"] == (*p.automatic)["decision"]["chosen"];
    }
  }
  if (n == 0) return nullptr;
  SelectionCounts c{.episodes = n,
                    .oracle = oracle,
                    .auto_goals = auto_goals,
                    .push_goals = push_goals,
                    .handle_goals = handle_goals,
                    .regret = regret,
                    .against_push = against_push,
                    .against_handle = against_handle,
                    .by_choice = by_choice,
                    .mismatches = mismatches,
                    .equals_chosen = equals_chosen,
                    .free_compared = free_compared,
                    .free_agrees = free_agrees,
                    .ev = cross_fitted_oracle(draws)};
  return selection_block(c);
}

json selection_block(const SelectionCounts& c) {
  const std::int64_t n = c.episodes;
  const bool push_better = c.push_goals >= c.handle_goals;
  const PairedTable& vs = push_better ? c.against_push : c.against_handle;
  const auto rate = [n](std::int64_t k) { return static_cast<double>(k) / static_cast<double>(n); };
  json out = {{"episodes", n},
              {"oracle",
               {{"goals", c.oracle},
                {"success_rate", rate(c.oracle)},
                {"ci95", interval_json(wilson_interval(c.oracle, n))}}},
              {"regret",
               {{"goals", c.oracle - c.auto_goals},
                {"rate", rate(c.oracle - c.auto_goals)},
                {"ci95", interval_json(c.regret.difference_ci95())}}},
              {"better_forced", push_better ? "push" : "handle"},
              {"auto_vs_better",
               {{"both", vs.both},
                {"auto_only", vs.a_only},
                {"forced_only", vs.b_only},
                {"neither", vs.neither},
                {"mcnemar_p", vs.mcnemar_p()},
                {"difference", vs.difference()},
                {"ci95", interval_json(vs.difference_ci95())}}},
              {"by_choice", c.by_choice},
              {"consistency",
               {{"episodes", n},
                {"auto_equals_chosen", c.equals_chosen},
                {"mismatches", c.mismatches},
                {"free_choice_compared", c.free_compared},
                {"free_choice_agrees", c.free_agrees}}}};
  const CrossFitOracle& ev = c.ev;
  if (ev.episodes > 0) {
    const auto ev_rate = [&](std::int64_t k) {
      return static_cast<double>(k) / static_cast<double>(ev.episodes);
    };
    out["ev_oracle"] = {{"goals", ev.goals},
                        {"episodes", ev.episodes},
                        {"rate", ev_rate(ev.goals)},
                        {"ci95", interval_json(wilson_interval(ev.goals, ev.episodes))}};
    out["ev_regret"] = {{"goals", ev.goals - ev.auto_goals},
                        {"rate", ev_rate(ev.goals - ev.auto_goals)},
                        {"ci95", interval_json(ev.against_auto.difference_ci95())}};
    out["ev_auto_agrees"] = {
        {"episodes", ev.episodes}, {"agrees", ev.auto_agrees}, {"share", ev_rate(ev.auto_agrees)}};
  }
  return out;
}

}  // namespace mslsim
