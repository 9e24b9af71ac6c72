// Issue 6: the corner benchmark's outcome rates at the default step agree with a 1 ms step
// within their 95% Wilson intervals (the step is a cost, not a result). Heavy: hundreds of
// episodes at 1 ms; the ctest label is `heavy_tests` (tools/run test -LE heavy skips it).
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

TEST(StepAgreement, CornerOutcomeRatesAtTheDefaultStepAgreeWithAOneMillisecondStep) {
  CornerRequest coarse;
  coarse.config = Config::defaults();
  coarse.episodes = kEpisodes;
  coarse.threads = 0;
  CornerRequest fine = coarse;
  fine.config.set_value("sim.dt", kFineStep, "test");
  ASSERT_GT(coarse.config.number("sim.dt"), kFineStep);
  const auto a = outcome_counts(run_corners(coarse));
  const auto b = outcome_counts(run_corners(fine));
  // Every outcome of every strategy: the two 95% intervals overlap.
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
          << strategy << " " << outcome << ": " << count(a) << " vs " << count(b) << " of " << kEpisodes;
    }
  }
}

}  // namespace
}  // namespace mslsim
