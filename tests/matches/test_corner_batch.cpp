// The corner batch (matches/corners/corner_batch.h): results independent of the thread count, both
// forced strategies real and auto at least as good, bad input named.
#include <gtest/gtest.h>

#include <algorithm>

#include "matches/corners/corner_batch.h"
#include "matches/corners/corner_situation.h"
#include "matches/version.h"
#include "tests/matches/corner_test_requests.h"

namespace mslsim {
namespace {

using testing::small_corner_request;
using testing::without_timing;

TEST(CornerBatch, ThreadCountDoesNotChangeTheResult) {
  CornerRequest one = small_corner_request(6);
  one.threads = 1;
  CornerRequest two = one;
  two.threads = 2;
  nlohmann::json a = without_timing(run_corners(one)), b = without_timing(run_corners(two));
  EXPECT_EQ(a, b);
}

// Both forced strategies are real (each scores in some corners and fails in others),
// and the selector, choosing between them corner by corner, scores at least as often as the
// better of the two on the same paired corners.
TEST(CornerBatch, BothForcedStrategiesAreRealAndAutoDoesAtLeastAsWell) {
  CornerRequest r;
  r.config = Config::defaults();
  r.seed = 1;
  r.episodes = 300;
  r.threads = 0;
  const nlohmann::json result = run_corners(r);
  const auto goals = [&](const char* s) { return result["strategies"][s]["goals"].get<int>(); };
  for (const char* forced : {"push", "handle"}) {
    EXPECT_GT(goals(forced), 0) << forced;
    EXPECT_LT(goals(forced), r.episodes) << forced;
  }
  EXPECT_GE(goals("auto"), std::max(goals("push"), goals("handle")))
      << "push " << goals("push") << ", handle " << goals("handle") << ", auto " << goals("auto");
}

// A result names the binary, carries what its config_hash covers (the world and each
// team's resolved agents.*, one team's own value in that team only), each record's situation, and
// no time to goal without a goal.
TEST(CornerBatch, TheResultNamesItsBinaryConfigurationAndSituations) {
  CornerRequest r = small_corner_request(6);
  r.seed = 1;
  r.config.set("home.agents.skill_selector.weights.push=0.7");
  const nlohmann::json result = run_corners(r);
  EXPECT_EQ(result["version"], std::string(mslsim_version()));
  const nlohmann::json& c = result["configuration"];
  EXPECT_EQ(config_hash_of(c), result["config_hash"]);
  EXPECT_DOUBLE_EQ(c["home"]["agents"]["skill_selector"]["weights"]["push"].get<double>(), 0.7);
  EXPECT_DOUBLE_EQ(c["away"]["agents"]["skill_selector"]["weights"]["push"].get<double>(),
                   Config::defaults().number("agents.skill_selector.weights.push"));
  EXPECT_DOUBLE_EQ(c["world"]["corner"]["duration"].get<double>(),
                   r.config.number("corner.duration"));
  EXPECT_FALSE(c["world"].contains("agents"));
  for (const auto& e : result["episode_results"]) {
    EXPECT_EQ(e["situation"],
              corner_situation_json(corner_situation(r.config, r.seed, e["episode"].get<int>())));
    if (e["outcome"] == "goal")
      EXPECT_GT(e["time_to_goal_s"].get<double>(), 0.0);
    else
      EXPECT_TRUE(e["time_to_goal_s"].is_null()) << e.dump();
  }
  for (const auto& [name, s] : result["strategies"].items()) {
    EXPECT_EQ(s["goals"].get<int>() == 0, s["time_to_goal_s"]["mean"].is_null()) << name;
    EXPECT_EQ(s["goals"].get<int>() == 0, s["time_to_goal_s"]["median"].is_null()) << name;
  }
}

TEST(CornerBatch, WithoutGoalsTheTimesToGoalAreNull) {
  CornerRequest r = small_corner_request(2);
  r.config.set("corner.duration=0.5");  // too short for any goal
  const nlohmann::json result = run_corners(r);
  for (const auto& [name, s] : result["strategies"].items()) {
    ASSERT_EQ(s["goals"], 0) << name;
    EXPECT_TRUE(s["time_to_goal_s"]["mean"].is_null()) << name;
    EXPECT_TRUE(s["time_to_goal_s"]["median"].is_null()) << name;
  }
}

TEST(CornerBatch, BadInputIsNamed) {
  CornerRequest r = small_corner_request(1);
  r.home = "no_such_team";
  EXPECT_THROW(run_corners(r), InputError);
  EXPECT_THROW(run_corners(small_corner_request(-1)), InputError);
}

}  // namespace
}  // namespace mslsim
