// Repeated noise draws of the same situations (corners --draws, docs/corners.md): draw d of
// episode k is episode k of a run with corner.noise_draw = d, outcome and time, strategy by
// strategy; the per-situation block counts the draws' goals; shards of a run with draws merge
// into exactly the unsharded result; and the decision-time features ride on every decision.
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <tuple>

#include "agents/corner_features.h"
#include "matches/config/config.h"
#include "matches/corners/corner_batch.h"
#include "matches/corners/corner_results.h"
#include "tests/matches/corner_test_requests.h"

namespace mslsim {
namespace {

using nlohmann::json;
using testing::small_corner_request;
using testing::without_timing;

constexpr int kEpisodes = 3;
constexpr int kDraws = 3;

const json& drawn() {
  static const json r = [] {
    CornerRequest req = small_corner_request(kEpisodes);
    req.draws = kDraws;
    req.threads = 2;
    return run_corners(req);
  }();
  return r;
}

// (episode, strategy) -> record, of the records of one draw.
std::map<std::pair<int, std::string>, json> of_draw(const json& result, int draw) {
  std::map<std::pair<int, std::string>, json> out;
  for (const auto& e : result["episode_results"])
    if (e["draw"] == draw) out[{e["episode"].get<int>(), e["strategy"].get<std::string>()}] = e;
  return out;
}

TEST(CornerDraws, EachDrawIsTheNoiseDrawRunEpisodeByEpisode) {
  const json& r = drawn();
  ASSERT_EQ(r["episode_results"].size(), static_cast<std::size_t>(kEpisodes * kDraws * 3));
  EXPECT_EQ(r["draws"], kDraws);
  int differing_outcomes = 0;
  for (int d = 0; d < kDraws; ++d) {
    CornerRequest single = small_corner_request(kEpisodes);
    single.config.set_value("corner.noise_draw", static_cast<std::int64_t>(d), "test");
    const json one = run_corners(single);
    const auto mine = of_draw(r, d);
    ASSERT_EQ(mine.size(), one["episode_results"].size()) << "draw " << d;
    for (const auto& e : one["episode_results"]) {
      const auto it = mine.find({e["episode"].get<int>(), e["strategy"].get<std::string>()});
      ASSERT_NE(it, mine.end());
      const json& m = it->second;
      EXPECT_EQ(m["draw"], d);
      EXPECT_EQ(m["outcome"], e["outcome"]) << "episode " << e["episode"] << " draw " << d;
      EXPECT_EQ(m["time_to_goal_s"], e["time_to_goal_s"]);
      EXPECT_EQ(m["chosen"], e["chosen"]);
      EXPECT_EQ(m["decision"], e["decision"]);
      EXPECT_EQ(m["situation"], e["situation"]);
    }
    if (d > 0)
      for (const auto& [key, m] : mine)
        differing_outcomes += m["decision"] != of_draw(r, 0)[key]["decision"];
  }
  // Other draws are other noise: some decision differs from draw 0's (the rankings are measured).
  EXPECT_GT(differing_outcomes, 0);
}

TEST(CornerDraws, OneDrawKeepsTheOrderOfEpisodesAndStrategies) {
  const json plain = run_corners(small_corner_request(2));
  EXPECT_EQ(plain["draws"], 1);
  const std::vector<std::string> order{"push", "handle", "auto"};
  ASSERT_EQ(plain["episode_results"].size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    const json& e = plain["episode_results"][i];
    EXPECT_EQ(e["episode"], static_cast<int>(i / 3));
    EXPECT_EQ(e["strategy"], order[i % 3]);
    EXPECT_EQ(e["draw"], 0);
  }
  // One draw: no cross-fitted oracle (it needs two halves).
  EXPECT_FALSE(plain["selection"].contains("ev_oracle"));
}

TEST(CornerDraws, SituationsCountEveryDrawsGoals) {
  const json& r = drawn();
  ASSERT_EQ(r["situations"].size(), static_cast<std::size_t>(kEpisodes));
  std::map<std::pair<int, std::string>, int> goals;
  for (const auto& e : r["episode_results"])
    goals[{e["episode"].get<int>(), e["strategy"].get<std::string>()}] += e["outcome"] == "goal";
  for (const auto& s : r["situations"]) {
    const int k = s["episode"];
    EXPECT_EQ(s["draws"], kDraws);
    for (const char* name : {"push", "handle", "auto"})
      EXPECT_EQ(s["goals"][name], (goals[{k, name}])) << k << name;
    // The first draw's decision's features.
    for (const auto& e : r["episode_results"]) {
      if (e["episode"] == k && e["draw"] == 0 && e["strategy"] == "push") {
        EXPECT_EQ(s["features"], e["decision"]["features"]);
      }
    }
  }
  // The per-strategy tallies count every episode: situations x draws.
  EXPECT_EQ(r["strategies"]["push"]["episodes"], kEpisodes * kDraws);
  EXPECT_EQ(r["selection"]["episodes"], kEpisodes * kDraws);
}

TEST(CornerDraws, ShardsOfDrawsMergeIntoTheUnshardedResult) {
  std::vector<json> shards;
  for (int k = 1; k <= 2; ++k) {
    CornerRequest req = small_corner_request(kEpisodes);
    req.draws = kDraws;
    req.shard = {k, 2};
    shards.push_back(run_corners(req));
  }
  json merged = without_timing(merge_corner_results(shards));
  json whole = without_timing(drawn());
  EXPECT_EQ(merged, whole);
}

TEST(CornerDraws, EveryDecisionCarriesEveryFeature) {
  for (const auto& e : drawn()["episode_results"]) {
    ASSERT_TRUE(e.contains("decision")) << e.dump();
    const json& f = e["decision"]["features"];
    for (const auto& field : agents::corner_feature_fields())
      EXPECT_TRUE(f.contains(field.name)) << field.name;
    // The spot's distances to the goal line and to the goal's centre (at x = 0): Pythagoras.
    const double x = f["receiver_x"], line = f["receiver_line_dist"],
                 goal = f["receiver_goal_dist"];
    EXPECT_NEAR(goal * goal, x * x + line * line, 1e-9);
    EXPECT_GT(line, 0.0);
  }
}

TEST(CornerDraws, NoDrawIsAnInputError) {
  CornerRequest req = small_corner_request(1);
  req.draws = 0;
  EXPECT_THROW(CornerBatch{req}, InputError);
}

}  // namespace
}  // namespace mslsim
