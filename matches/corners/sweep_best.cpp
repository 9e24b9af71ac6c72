#include "matches/corners/sweep_best.h"

#include <cstdint>

#include "matches/statistics.h"

namespace mslsim {

using nlohmann::json;

namespace {

std::int64_t goals_of(const EpisodeGoals& g) {
  std::int64_t n = 0;
  for (const auto& [episode, goal] : g) n += goal;
  return n;
}

double rate_of(const EpisodeGoals& g) {
  return g.empty() ? 0.0 : static_cast<double>(goals_of(g)) / static_cast<double>(g.size());
}

// goals_a / n_a == goals_b / n_b without rounding (a tie is exact).
bool same_rate(const EpisodeGoals& a, const EpisodeGoals& b) {
  return goals_of(a) * static_cast<std::int64_t>(b.size()) ==
         goals_of(b) * static_cast<std::int64_t>(a.size());
}
bool higher_rate(const EpisodeGoals& a, const EpisodeGoals& b) {
  return goals_of(a) * static_cast<std::int64_t>(b.size()) >
         goals_of(b) * static_cast<std::int64_t>(a.size());
}

}  // namespace

SweepBest sweep_best(const std::vector<EpisodeGoals>& rows) {
  SweepBest out;
  if (rows.empty()) {
    out.best = {
        {"row", nullptr}, {"success_rate", nullptr}, {"tie", false}, {"tied_rows", json::array()}};
    return out;
  }
  std::size_t best = 0;
  for (std::size_t i = 1; i < rows.size(); ++i)
    if (higher_rate(rows[i], rows[best])) best = i;
  json tied = json::array();
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (same_rate(rows[i], rows[best])) tied.push_back(i);
  out.best = {{"row", best},
              {"success_rate", rate_of(rows[best])},
              {"tie", tied.size() > 1},
              {"tied_rows", tied}};
  for (std::size_t i = 0; i < rows.size(); ++i) {
    PairedTable t;
    for (const auto& [episode, a] : rows[i]) {
      const auto it = rows[best].find(episode);
      if (it != rows[best].end()) t.add(a, it->second);
    }
    const Interval ci = t.difference_ci95();
    out.against_best.push_back({{"row", best},
                                {"both", t.both},
                                {"a_only", t.a_only},
                                {"b_only", t.b_only},
                                {"neither", t.neither},
                                {"mcnemar_p", t.mcnemar_p()},
                                {"difference", t.difference()},
                                {"difference_ci95", {ci.lo, ci.hi}}});
  }
  return out;
}

std::vector<std::vector<std::size_t>> same_rates_other_choices(const json& rows) {
  const auto same_goals = [](const json& a, const json& b) {
    if (a.size() != b.size()) return false;
    for (const auto& [name, s] : a.items())
      if (!b.contains(name) || s.value("goals", -1) != b[name].value("goals", -1) ||
          s.value("episodes", -1) != b[name].value("episodes", -1))
        return false;
    return true;
  };
  const auto other_choices = [](const json& a, const json& b) {
    for (const auto& [name, s] : a.items())
      if (s.value("chosen", json()) != b[name].value("chosen", json())) return true;
    return false;
  };
  std::vector<std::vector<std::size_t>> out(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t j = 0; j < rows.size(); ++j)
      if (i != j && same_goals(rows[i]["strategies"], rows[j]["strategies"]) &&
          other_choices(rows[i]["strategies"], rows[j]["strategies"]))
        out[i].push_back(j);
  return out;
}

std::string choices_text(const json& strategy) {
  std::string text;
  if (!strategy.contains("chosen") || !strategy["chosen"].is_object()) return text;
  for (const auto& [skill, count] : strategy["chosen"].items())
    text += (text.empty() ? "" : " / ") + skill + " " + count.dump();
  return text;
}

}  // namespace mslsim
