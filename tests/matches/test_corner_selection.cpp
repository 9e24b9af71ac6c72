// The corner play's selector against the forced plays (matches/corners/corner_selection.h):
// worked tables of the oracle, the regret and auto against the better forced play, and, on real
// episodes, that auto plays exactly the forced play it chose, episode by episode, whether the
// play is decided at the taker or before START.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "matches/corners/corner_batch.h"
#include "matches/corners/corner_selection.h"
#include "matches/statistics.h"
#include "tests/matches/corner_test_requests.h"

namespace mslsim {
namespace {

using nlohmann::json;

json record(int episode, const std::string& strategy, bool goal, const std::string& chosen) {
  json e = {{"episode", episode},
            {"strategy", strategy},
            {"outcome", goal ? "goal" : "saved"},
            {"chosen", chosen}};
  e["decision"] = {{"chosen", chosen}, {"free_choice", chosen}};
  return e;
}

// Four episodes by hand: (push, handle, auto, auto's choice) = (goal, -, goal, push),
// (-, goal, -, push), (-, -, -, pass), (goal, goal, goal, pass).
json worked_episodes() {
  json e = json::array();
  const struct {
    bool push, handle, automatic;
    const char* chosen;
  } rows[] = {{true, false, true, "push"},
              {false, true, false, "push"},
              {false, false, false, "pass"},
              {true, true, true, "pass"}};
  for (int k = 0; k < 4; ++k) {
    e.push_back(record(k, "push", rows[k].push, rows[k].chosen));
    e.push_back(record(k, "handle", rows[k].handle, rows[k].chosen));
    e.push_back(record(k, "auto", rows[k].automatic, rows[k].chosen));
  }
  // Auto's free choice recorded under the forced plays; episode 1's handle disagrees.
  e[4]["decision"]["free_choice"] = "pass";
  return e;
}

TEST(CornerSelection, AWorkedTable) {
  const json s = corner_selection(worked_episodes());
  ASSERT_TRUE(s.is_object());
  EXPECT_EQ(s["episodes"], 4);
  // Oracle: episodes 0, 1, 3 had a forced goal.
  EXPECT_EQ(s["oracle"]["goals"], 3);
  const Interval o = wilson_interval(3, 4);
  EXPECT_DOUBLE_EQ(s["oracle"]["ci95"][0].get<double>(), o.lo);
  // Auto scored 2: regret 1 goal, episode 1 (oracle only), none the other way.
  EXPECT_EQ(s["regret"]["goals"], 1);
  EXPECT_DOUBLE_EQ(s["regret"]["rate"].get<double>(), 0.25);
  const Interval r = paired_difference_interval(2, 1, 0, 1);
  EXPECT_DOUBLE_EQ(s["regret"]["ci95"][0].get<double>(), r.lo);
  EXPECT_DOUBLE_EQ(s["regret"]["ci95"][1].get<double>(), r.hi);
  // Push 2 goals, handle 2: a tie goes to push; auto against push: both 2, neither 2.
  EXPECT_EQ(s["better_forced"], "push");
  EXPECT_EQ(s["auto_vs_better"]["both"], 2);
  EXPECT_EQ(s["auto_vs_better"]["auto_only"], 0);
  EXPECT_EQ(s["auto_vs_better"]["forced_only"], 0);
  EXPECT_DOUBLE_EQ(s["auto_vs_better"]["mcnemar_p"].get<double>(), 1.0);
  // By choice: push chosen in 0 and 1 (auto 1 goal, push 1, handle 1); pass in 2 and 3.
  EXPECT_EQ(s["by_choice"]["push"]["episodes"], 2);
  EXPECT_EQ(s["by_choice"]["push"]["handle_goals"], 1);
  EXPECT_EQ(s["by_choice"]["pass"]["auto_goals"], 1);
  // Auto's outcome is the chosen forced play's in all four: 0 (push goal), 1 (push saved),
  // 2 (handle saved), 3 (handle goal).
  EXPECT_EQ(s["consistency"]["auto_equals_chosen"], 4);
  EXPECT_TRUE(s["consistency"]["mismatches"].empty());
  EXPECT_EQ(s["consistency"]["free_choice_compared"], 8);
  EXPECT_EQ(s["consistency"]["free_choice_agrees"], 7);
}

TEST(CornerSelection, AMismatchIsNamedAndIncompleteEpisodesAreLeftOut) {
  json e = worked_episodes();
  e[0]["outcome"] = "blocked";  // episode 0's push: auto chose it and scored, it did not
  e.push_back(record(9, "push", true, "push"));  // no handle, no auto: not paired
  const json s = corner_selection(e);
  EXPECT_EQ(s["episodes"], 4);
  EXPECT_EQ(s["consistency"]["auto_equals_chosen"], 3);
  EXPECT_EQ(s["consistency"]["mismatches"], json::array({0}));
  // Auto scored in episode 0 where neither forced play did: the regret counts it the other way.
  EXPECT_EQ(s["regret"]["goals"], 0);
}

TEST(CornerSelection, NothingToCompareWithoutTheThreeStrategies) {
  json e = json::array({record(0, "push", true, "push"), record(0, "auto", true, "push")});
  EXPECT_TRUE(corner_selection(e).is_null());
  EXPECT_TRUE(corner_selection(json::array()).is_null());
}

// The selector's contract on real episodes: with the play decided at the taker or before START,
// auto's outcome is, episode by episode, the outcome of the forced play it chose, and each
// forced play's free choice is auto's choice (the three play alike up to the decision).
class AutoPlaysTheForcedPlayItChose : public ::testing::TestWithParam<const char*> {};

TEST_P(AutoPlaysTheForcedPlayItChose, EpisodeByEpisode) {
  CornerRequest r = testing::small_corner_request(12);
  r.threads = 2;
  r.config.set_value("agents.set_play.corner_decide", std::string(GetParam()), "test");
  const json result = run_corners(r);
  EXPECT_EQ(result["decide"], GetParam());
  std::map<std::pair<int, std::string>, json> by;
  for (const auto& e : result["episode_results"])
    by[{e["episode"].get<int>(), e["strategy"].get<std::string>()}] = e;
  int decided = 0;
  for (int k = 0; k < 12; ++k) {
    const json& a = by.at({k, "auto"});
    if (!a.contains("decision")) continue;
    ++decided;
    EXPECT_EQ(a["decision"]["at"], GetParam()) << "episode " << k;
    const std::string chosen = a["decision"]["chosen"];
    const json& forced = by.at({k, chosen == "push" ? "push" : "handle"});
    EXPECT_EQ(forced["outcome"], a["outcome"]) << "episode " << k << ", auto chose " << chosen;
    EXPECT_EQ(forced["time_to_goal_s"], a["time_to_goal_s"]) << "episode " << k;
    for (const char* s : {"push", "handle"}) {
      const json& f = by.at({k, s});
      ASSERT_TRUE(f.contains("decision")) << "episode " << k << " " << s;
      EXPECT_EQ(f["decision"]["free_choice"], chosen) << "episode " << k << " " << s;
      EXPECT_EQ(f["decision"]["t"], a["decision"]["t"]) << "episode " << k << " " << s;
      EXPECT_EQ(f["decision"]["chosen"], s == std::string("push") ? "push" : "pass");
    }
  }
  EXPECT_GE(decided, 10);
  EXPECT_TRUE(result["selection"]["consistency"]["mismatches"].empty());
}

INSTANTIATE_TEST_SUITE_P(Decide, AutoPlaysTheForcedPlayItChose,
                         ::testing::Values("taker", "setup"));

}  // namespace
}  // namespace mslsim
