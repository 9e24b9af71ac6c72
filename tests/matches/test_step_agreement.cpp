// The corner benchmark's outcome rates at the default step agree with a 1 ms step and
// the full strategy rate within their 95% Wilson intervals, and the paired goals pass the exact
// McNemar test (the step is a cost, not a result); so does deciding on events
// (agents.rates.deliberation on_events, docs/design.md §1) against the every-tick reference.
// Heavy: hundreds of episodes at 1 ms; the ctest label is `heavy_tests` (tools/run test -LE heavy
// skips it). The 2000-corner runs at three seeds: docs/defaults.md.
#include <gtest/gtest.h>

#include <cstdint>
#include <map>
#include <string>
#include <utility>

#include "matches/corners/corner_benchmark.h"
#include "matches/statistics.h"

namespace mslsim {
namespace {

constexpr int kEpisodes = 200;
constexpr double kFineStep = 0.001;  // s

std::map<std::string, std::map<std::string, int>> outcome_counts(const nlohmann::json& result) {
  std::map<std::string, std::map<std::string, int>> counts;
  for (const auto& e : result.at("episode_results"))
    ++counts[e.at("strategy").get<std::string>()][e.at("outcome").get<std::string>()];
  return counts;
}

// Every outcome of every strategy: the two 95% Wilson intervals overlap.
void expect_outcome_rates_agree(const nlohmann::json& result_a, const nlohmann::json& result_b,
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
      const Interval ia = wilson_interval(count(a), kEpisodes),
                     ib = wilson_interval(count(b), kEpisodes);
      EXPECT_TRUE(ia.lo <= ib.hi && ib.lo <= ia.hi)
          << what << ": " << strategy << " " << outcome << ": " << count(a) << " vs " << count(b)
          << " of " << kEpisodes;
    }
  }
}

// Paired: episode k is the same corner at both steps, so a step that changed the outcome would
// show in the discordant pairs long before the intervals part. Per strategy, goal or not: the
// exact McNemar test does not reject equality at the 1% level.
void expect_paired_goals_agree(const nlohmann::json& result_a, const nlohmann::json& result_b,
                               const char* what) {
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

// The fine reference: a 1 ms step and the strategy at the thesis' 1 kHz (§2.2.1, §3.3).
constexpr double kFullStrategyRate = 1000.0;  // Hz

CornerRequest default_request() {
  CornerRequest r;
  r.config = Config::defaults();
  r.episodes = kEpisodes;
  r.threads = 0;
  return r;
}

TEST(StepAgreement, CornerOutcomeRatesAtTheDefaultsAgreeWithTheFineReference) {
  const CornerRequest coarse = default_request();
  CornerRequest fine = coarse;
  fine.config.set_value("sim.dt", kFineStep, "test");
  fine.config.set_value("agents.rates.strategy_hz", kFullStrategyRate, "test");
  ASSERT_GT(coarse.config.number("sim.dt"), kFineStep);
  const nlohmann::json a = run_corners(coarse), b = run_corners(fine);
  expect_outcome_rates_agree(a, b, "default vs 1 ms step, 1 kHz strategy");
  expect_paired_goals_agree(a, b, "default vs 1 ms step, 1 kHz strategy");
}

TEST(StepAgreement, CornerOutcomeRatesOnEventsAgreeWithTheEveryTickFineReference) {
  CornerRequest events = default_request();
  events.config.set_value("agents.rates.deliberation", "on_events", "test");
  CornerRequest fine = default_request();
  fine.config.set_value("sim.dt", kFineStep, "test");
  fine.config.set_value("agents.rates.strategy_hz", kFullStrategyRate, "test");
  fine.config.set_value("agents.rates.deliberation", "every_tick", "test");
  const nlohmann::json a = run_corners(events), b = run_corners(fine);
  expect_outcome_rates_agree(a, b, "on_events vs every tick at 1 ms, 1 kHz strategy");
  expect_paired_goals_agree(a, b, "on_events vs every tick at 1 ms, 1 kHz strategy");
}

}  // namespace
}  // namespace mslsim
