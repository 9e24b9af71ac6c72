// Deciding on events (agents.rates.deliberation on_events, docs/design.md §1) against deciding at
// every tick, small enough for the suite: on paired corners at a seed no default was tuned on,
// the outcome rates agree within their 95% Wilson intervals and the paired goals pass the exact
// McNemar test; and the default plays as the mode it names, episode by episode. The
// large runs against the 1 ms reference (2000 corners at three seeds): docs/defaults.md and the
// heavy test tests/matches/test_step_agreement.cpp.
#include <gtest/gtest.h>

#include <string>

#include "matches/corners/corner_benchmark.h"
#include "tests/matches/outcome_agreement.h"

namespace mslsim {
namespace {

constexpr int kEpisodes = 60;
constexpr std::uint64_t kSeed = 21;  // not among the tuning seeds (README, Findings)

CornerRequest request(const char* deliberation) {
  CornerRequest r;
  r.config = Config::defaults();
  if (deliberation) r.config.set_value("agents.rates.deliberation", deliberation, "test");
  r.seed = kSeed;
  r.episodes = kEpisodes;
  r.threads = 0;
  return r;
}

TEST(DeliberationAgreement, OnEventsAgreesWithEveryTickOnPairedCorners) {
  const nlohmann::json every = run_corners(request("every_tick")),
                       events = run_corners(request("on_events"));
  expect_outcome_rates_agree(events, every, kEpisodes, "on_events vs every_tick");
  expect_paired_goals_agree(events, every, "on_events vs every_tick");
  // The default is one of the two named modes and plays as it, episode by episode.
  const std::string mode = Config::defaults().text("agents.rates.deliberation");
  const nlohmann::json& named = mode == "on_events" ? events : every;
  EXPECT_EQ(run_corners(request(nullptr)).at("episode_results"), named.at("episode_results"));
}

}  // namespace
}  // namespace mslsim
