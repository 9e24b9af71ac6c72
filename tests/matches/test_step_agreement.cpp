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
#include "tests/matches/outcome_agreement.h"

namespace mslsim {
namespace {

constexpr int kEpisodes = 200;
constexpr double kFineStep = 0.001;  // s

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
  expect_outcome_rates_agree(a, b, kEpisodes, "default vs 1 ms step, 1 kHz strategy");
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
  expect_outcome_rates_agree(a, b, kEpisodes, "on_events vs every tick at 1 ms, 1 kHz strategy");
  expect_paired_goals_agree(a, b, "on_events vs every tick at 1 ms, 1 kHz strategy");
}

}  // namespace
}  // namespace mslsim
