// The corner benchmark's results (matches/corners/corner_results.h): shards that merge into exactly
// the unsharded result, foreign or missing shards refused, statistics that agree with the
// episode records.
#include <gtest/gtest.h>

#include <algorithm>

#include "matches/corners/corner_batch.h"
#include "tests/matches/corner_test_requests.h"
#include "matches/corners/corner_results.h"
#include "matches/statistics.h"

namespace mslsim {
namespace {

using testing::small_corner_request;
using testing::without_timing;

TEST(CornerResults, ShardsMergeIntoTheUnshardedResult) {
  const CornerRequest whole = small_corner_request(7);
  std::vector<nlohmann::json> shards;
  for (int k = 1; k <= 3; ++k) {
    CornerRequest part = whole;
    part.shard = {k, 3};
    shards.push_back(run_corners(part));
  }
  EXPECT_EQ(without_timing(merge_corner_results(shards)), without_timing(run_corners(whole)));
  // Shards in any order give the same merge.
  std::swap(shards[0], shards[2]);
  EXPECT_EQ(without_timing(merge_corner_results(shards)), without_timing(run_corners(whole)));
}

TEST(CornerResults, MergeRejectsForeignOrMissingShards) {
  CornerRequest part = small_corner_request(2);
  part.shard = {1, 2};
  const nlohmann::json a = run_corners(part);
  EXPECT_THROW(merge_corner_results({a}), InputError);     // shard 2 missing
  EXPECT_THROW(merge_corner_results({a, a}), InputError);  // shard 1 twice
  CornerRequest other = part;
  other.seed = 12;
  other.shard = {2, 2};
  EXPECT_THROW(merge_corner_results({a, run_corners(other)}), InputError);  // other seed
}

TEST(CornerResults, StatisticsAgreeWithTheEpisodeRecords) {
  const nlohmann::json r = run_corners(small_corner_request(8));
  for (const auto& name : r["strategy_order"]) {
    const auto& s = r["strategies"][name.get<std::string>()];
    int goals = 0, n = 0, outcome_sum = 0;
    for (const auto& e : r["episode_results"])
      if (e["strategy"] == name) {
        ++n;
        goals += e["outcome"] == "goal";
      }
    for (const auto& [k, v] : s["outcomes"].items()) outcome_sum += v.get<int>();
    EXPECT_EQ(s["episodes"].get<int>(), n);
    EXPECT_EQ(s["goals"].get<int>(), goals);
    EXPECT_EQ(outcome_sum, n);
    const Interval ci = wilson_interval(goals, n);
    EXPECT_DOUBLE_EQ(s["ci95"][0].get<double>(), ci.lo);
    EXPECT_DOUBLE_EQ(s["ci95"][1].get<double>(), ci.hi);
  }
  ASSERT_EQ(r["paired"].size(), 3u);
  for (const auto& p : r["paired"])
    EXPECT_EQ(p["both"].get<int>() + p["a_only"].get<int>() + p["b_only"].get<int>() +
                  p["neither"].get<int>(),
              8);
}

}  // namespace
}  // namespace mslsim
