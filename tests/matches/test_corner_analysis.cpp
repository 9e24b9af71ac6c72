// Per-situation analysis (matches/corners/corner_analysis.h, `mslsim analyze`): hand-worked
// results binned by one feature and by two, a text feature's categories, and bad requests.
#include <gtest/gtest.h>

#include "matches/config/config.h"
#include "matches/corners/corner_analysis.h"
#include "matches/statistics.h"

namespace mslsim {
namespace {

using nlohmann::json;

json record(int k, int draw, const std::string& strategy, bool goal, double line, double lateral,
            const char* failed, const char* chosen) {
  json e = {{"episode", k},
            {"draw", draw},
            {"strategy", strategy},
            {"outcome", goal ? "goal" : "saved"},
            {"chosen", chosen}};
  e["decision"] = {{"chosen", chosen},
                   {"push_failed", failed},
                   {"features", {{"receiver_line_dist", line}, {"receiver_lateral", lateral}}}};
  return e;
}

// Ten situations at 1 .. 10 m from the goal line: the push scores at 1 .. 5 m, handling at
// 6 .. 10 m; auto pushes everywhere and so scores at 1 .. 5 m. Lateral 0 m for odd k, 2 m for even.
json worked() {
  json episodes = json::array();
  for (int k = 0; k < 10; ++k) {
    const double line = k + 1.0, lateral = k % 2 ? 0.0 : 2.0;
    const bool near = line <= 5.0;
    const char* failed = k < 3 ? "none" : "ball_path_blocked";
    episodes.push_back(record(k, 0, "push", near, line, lateral, failed, "push"));
    episodes.push_back(record(k, 0, "handle", !near, line, lateral, failed, "pass"));
    episodes.push_back(record(k, 0, "auto", near, line, lateral, failed, "push"));
  }
  return {{"schema", "mslsim.corners/1"}, {"seed", 3}, {"draws", 1}, {"episode_results", episodes}};
}

TEST(CornerAnalysis, TwoQuantileBinsOfTheLineDistance) {
  const json a = corner_analysis(worked(), {"receiver_line_dist"}, 2);
  EXPECT_EQ(a["episodes"], 10);
  // Ten sorted values, two bins: the edge is the value of rank floor(1 * 10 / 2) = 5: 6 m.
  ASSERT_EQ(a["edges"]["receiver_line_dist"], json::array({6.0}));
  ASSERT_EQ(a["bins"].size(), 2u);
  const json& near = a["bins"][0];
  EXPECT_EQ(near["key"][0]["lo"], 1.0);
  EXPECT_EQ(near["key"][0]["hi"], 6.0);
  EXPECT_EQ(near["episodes"], 5);
  EXPECT_EQ(near["push"]["goals"], 5);
  EXPECT_EQ(near["handle"]["goals"], 0);
  EXPECT_DOUBLE_EQ(near["difference"].get<double>(), 1.0);
  const Interval d = paired_difference_interval(0, 5, 0, 0);
  EXPECT_DOUBLE_EQ(near["difference_ci95"][0].get<double>(), d.lo);
  EXPECT_DOUBLE_EQ(near["mcnemar_p"].get<double>(), 2.0 / 32.0);  // exact: 2 * 0.5^5
  EXPECT_TRUE(near["significant"].get<bool>());
  const Interval w = wilson_interval(5, 5);
  EXPECT_DOUBLE_EQ(near["push"]["ci95"][0].get<double>(), w.lo);
  EXPECT_EQ(near["auto"]["push_chosen"], 5);
  const json& far = a["bins"][1];
  EXPECT_EQ(far["key"][0]["hi"], 10.0);
  EXPECT_EQ(far["handle"]["goals"], 5);
  EXPECT_DOUBLE_EQ(far["difference"].get<double>(), -1.0);
  EXPECT_EQ(far["auto"]["goals"], 0);  // auto pushed where handling scored
}

TEST(CornerAnalysis, TwoFeaturesMakeAGrid) {
  const json a = corner_analysis(worked(), {"receiver_line_dist", "receiver_lateral"}, 2);
  // Lateral: the value of rank 5 of {0 x5, 2 x5} is 2: bins [0, 2) and [2, 2].
  ASSERT_EQ(a["edges"]["receiver_lateral"], json::array({2.0}));
  ASSERT_EQ(a["bins"].size(), 4u);
  // Near (1 .. 5 m) and lateral 2 m: k = 0, 2, 4 (1, 3, 5 m).
  const json& b = a["bins"][1];
  EXPECT_EQ(b["key"][1]["lo"], 2.0);
  EXPECT_EQ(b["episodes"], 3);
  EXPECT_EQ(b["push"]["goals"], 3);
}

TEST(CornerAnalysis, ATextFeatureHasABinPerValue) {
  const json a = corner_analysis(worked(), {"push_failed"}, 5);
  ASSERT_EQ(a["bins"].size(), 2u);
  EXPECT_EQ(a["bins"][0]["key"][0]["value"], "ball_path_blocked");
  EXPECT_EQ(a["bins"][0]["episodes"], 7);
  EXPECT_EQ(a["bins"][1]["key"][0]["value"], "none");
  EXPECT_EQ(a["bins"][1]["push"]["goals"], 3);
}

TEST(CornerAnalysis, EqualValuesShareOneBin) {
  json r = worked();
  for (auto& e : r["episode_results"]) e["decision"]["features"]["receiver_line_dist"] = 4.0;
  const json a = corner_analysis(r, {"receiver_line_dist"}, 4);
  EXPECT_EQ(a["bins"].size(), 1u);
  EXPECT_EQ(a["bins"][0]["episodes"], 10);
}

TEST(CornerAnalysis, BadRequestsAreInputErrors) {
  EXPECT_THROW(corner_analysis(worked(), {"no_such_feature"}, 5), InputError);
  EXPECT_THROW(corner_analysis(worked(), {"receiver_line_dist"}, 0), InputError);
  EXPECT_THROW(corner_analysis(worked(), {"a", "b", "c"}, 5), InputError);
  json sweep = worked();
  sweep["schema"] = "mslsim.sweep/1";
  EXPECT_THROW(corner_analysis(sweep, {"receiver_line_dist"}, 5), InputError);
  json only_auto = worked();
  json kept = json::array();
  for (const auto& e : only_auto["episode_results"])
    if (e["strategy"] == "auto") kept.push_back(e);
  only_auto["episode_results"] = kept;
  EXPECT_THROW(corner_analysis(only_auto, {"receiver_line_dist"}, 5), InputError);
}

}  // namespace
}  // namespace mslsim
