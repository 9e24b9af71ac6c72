// Issue 6: the corner benchmark's outcome rates at the default step agree with a 1 ms step and
// the full strategy rate within their 95% Wilson intervals (the step is a cost, not a result). Heavy: hundreds of episodes at 1 ms; the ctest label is
// `heavy_tests` (tools/run test -LE heavy skips it).
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "matches/corner_benchmark.h"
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
void expect_outcome_rates_agree(const nlohmann::json& result_a, const nlohmann::json& result_b, const char* what) {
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
      const Interval ia = wilson_interval(count(a), kEpisodes), ib = wilson_interval(count(b), kEpisodes);
      EXPECT_TRUE(ia.lo <= ib.hi && ib.lo <= ia.hi)
          << what << ": " << strategy << " " << outcome << ": " << count(a) << " vs " << count(b) << " of " << kEpisodes;
    }
  }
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
  expect_outcome_rates_agree(run_corners(coarse), run_corners(fine), "default vs 1 ms step, 1 kHz strategy");
}

}  // namespace
}  // namespace mslsim
