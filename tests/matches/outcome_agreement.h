// Two corner results of the same situations agree: every outcome's rate within the other's 95%
// Wilson interval, and the paired goals not told apart by the exact McNemar test
// (tests/matches/test_step_agreement.cpp, test_deliberation_agreement.cpp).
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <map>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

#include "matches/statistics.h"

namespace mslsim {

inline std::map<std::string, std::map<std::string, int>> outcome_counts(
    const nlohmann::json& result) {
  std::map<std::string, std::map<std::string, int>> counts;
  for (const auto& e : result.at("episode_results"))
    ++counts[e.at("strategy").get<std::string>()][e.at("outcome").get<std::string>()];
  return counts;
}

// Every outcome of every strategy: the two 95% Wilson intervals overlap.
inline void expect_outcome_rates_agree(const nlohmann::json& result_a,
                                       const nlohmann::json& result_b, int episodes,
                                       const char* what) {
  const auto a = outcome_counts(result_a);
  const auto b = outcome_counts(result_b);
  for (const auto& [strategy, by_outcome] : a) {
    for (const char* outcome : {"goal", "saved", "blocked", "intercepted", "out", "timeout"}) {
      const auto count = [&](const auto& m) {
        const auto s = m.find(strategy);
        if (s == m.end()) return 0;
        const auto o = s->second.find(outcome);
        return o == s->second.end() ? 0 : o->second;
      };
      const Interval ia = wilson_interval(count(a), episodes),
                     ib = wilson_interval(count(b), episodes);
      EXPECT_TRUE(ia.lo <= ib.hi && ib.lo <= ia.hi)
          << what << ": " << strategy << " " << outcome << ": " << count(a) << " vs " << count(b)
          << " of " << episodes;
    }
  }
}

// Paired: episode k is the same corner at both steps, so a step that changed the outcome would
// show in the discordant pairs long before the intervals part. Per strategy, goal or not: the
// exact McNemar test does not reject equality at the 1% level.
inline void expect_paired_goals_agree(const nlohmann::json& result_a,
                                      const nlohmann::json& result_b, const char* what) {
  std::map<std::pair<std::string, int>, bool> goal_a;
  for (const auto& e : result_a.at("episode_results"))
    goal_a[{e.at("strategy").get<std::string>(), e.at("episode").get<int>()}] =
        e.at("outcome") == "goal";
  std::map<std::string, std::pair<std::int64_t, std::int64_t>> discordant;
  int paired = 0;
  for (const auto& e : result_b.at("episode_results")) {
    const std::string strategy = e.at("strategy").get<std::string>();
    const auto a = goal_a.find({strategy, e.at("episode").get<int>()});
    if (a == goal_a.end()) continue;
    ++paired;
    const bool b = e.at("outcome") == "goal";
    auto& [a_only, b_only] = discordant[strategy];
    a_only += a->second && !b;
    b_only += b && !a->second;
  }
  EXPECT_EQ(paired, static_cast<int>(goal_a.size()));
  for (const auto& [strategy, d] : discordant)
    EXPECT_GE(mcnemar_exact_p(d.first, d.second), 0.01)
        << what << ": " << strategy << " goals only at the first " << d.first
        << ", only at the second " << d.second;
}

}  // namespace mslsim
