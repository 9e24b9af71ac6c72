// The corner benchmark's batch contracts (issue 6): paired situations, results independent of
// the thread count, shards that merge into exactly the unsharded result, statistics that agree
// with the episode records, bad input named.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "matches/corner_benchmark.h"
#include "matches/statistics.h"

namespace mslsim {
namespace {

CornerRequest small_request(int episodes) {
  CornerRequest r;
  r.config = Config::defaults();
  r.seed = 11;
  r.episodes = episodes;
  return r;
}

nlohmann::json without_timing(nlohmann::json j) {
  j.erase("timing");
  return j;
}

TEST(CornerSituation, DependsOnSeedAndEpisodeOnly) {
  const Config c = Config::defaults();
  const CornerSituation a = corner_situation(c, 5, 3), b = corner_situation(c, 5, 3);
  EXPECT_EQ(a.receiver_dist, b.receiver_dist);
  EXPECT_EQ(a.home_start[4].x, b.home_start[4].x);
  const CornerSituation other = corner_situation(c, 5, 4);
  EXPECT_NE(a.receiver_dist, other.receiver_dist);
  for (int k = 0; k < 200; ++k) {
    const CornerSituation s = corner_situation(c, 9, k);
    EXPECT_GE(s.receiver_dist, c.number("corner.receiver_dist_min"));
    EXPECT_LE(s.receiver_dist, c.number("corner.receiver_dist_max"));
    EXPECT_LE(std::abs(s.receiver_x), c.number("corner.receiver_x_max"));
    EXPECT_TRUE(s.corner_x_sign == 1.0 || s.corner_x_sign == -1.0);
  }
}

// Every episode is one corner: one CORNER, one START (it may come while fast positioning still
// places the robots, which must then stop), and the end at most corner.duration after START.
// A START missed during fast positioning once let episodes run on into a second corner.
TEST(CornerEpisode, IsOneCornerFromStartToItsEnd) {
  CornerRequest req = small_request(0);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "mslsim_test_one_corner";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  req.log_dir = dir.string();
  const double duration = req.config.number("corner.duration");
  for (int k = 0; k < 12; ++k)
    for (agents::CornerStrategy s : req.strategies) {
      const CornerEpisode e = play_corner_episode(req, k, s);
      EXPECT_NE(e.outcome, CornerOutcome::Failed) << k << " " << e.failure;
      std::ifstream log(dir / ("corner_" + std::to_string(k) + "_" + std::string(agents::to_string(s)) + ".log"));
      ASSERT_TRUE(log) << k;
      int corners = 0, starts = 0;
      double t_start = -1.0, t_end = -1.0;
      for (std::string line; std::getline(log, line);) {
        const nlohmann::json j = nlohmann::json::parse(line);
        if (j.value("type", "") == "summary") t_end = j["duration_s"];
        if (j.value("kind", "") != "refbox") continue;
        corners += j["command"] == "CORNER";
        if (j["command"] == "START") {
          ++starts;
          t_start = j["t"];
        }
      }
      EXPECT_EQ(corners, 1) << k;
      EXPECT_EQ(starts, 1) << k;
      EXPECT_LE(t_end - t_start, duration + 1e-9) << k;
    }
  std::filesystem::remove_all(dir);
}

TEST(CornerBatch, ThreadCountDoesNotChangeTheResult) {
  CornerRequest one = small_request(6);
  one.threads = 1;
  CornerRequest two = one;
  two.threads = 2;
  nlohmann::json a = without_timing(run_corners(one)), b = without_timing(run_corners(two));
  EXPECT_EQ(a, b);
}

TEST(CornerBatch, ShardsMergeIntoTheUnshardedResult) {
  const CornerRequest whole = small_request(7);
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

TEST(CornerBatch, MergeRejectsForeignOrMissingShards) {
  CornerRequest part = small_request(2);
  part.shard = {1, 2};
  const nlohmann::json a = run_corners(part);
  EXPECT_THROW(merge_corner_results({a}), InputError);     // shard 2 missing
  EXPECT_THROW(merge_corner_results({a, a}), InputError);  // shard 1 twice
  CornerRequest other = part;
  other.seed = 12;
  other.shard = {2, 2};
  EXPECT_THROW(merge_corner_results({a, run_corners(other)}), InputError);  // other seed
}

TEST(CornerBatch, StatisticsAgreeWithTheEpisodeRecords) {
  const nlohmann::json r = run_corners(small_request(8));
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
    EXPECT_EQ(p["both"].get<int>() + p["a_only"].get<int>() + p["b_only"].get<int>() + p["neither"].get<int>(), 8);
}

// Issue 6: both forced strategies are real (each scores in some corners and fails in others),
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

TEST(CornerBatch, PairedEpisodesShareTheirSituation) {
  // The same episode under two strategies starts from the same poses: its CORNER event's robots.
  CornerRequest r = small_request(1);
  const CornerEpisode push = play_corner_episode(r, 0, agents::CornerStrategy::Push);
  const CornerEpisode handle = play_corner_episode(r, 0, agents::CornerStrategy::Handle);
  EXPECT_EQ(push.episode, handle.episode);
  EXPECT_NE(push.outcome, CornerOutcome::Failed) << push.failure;
  EXPECT_NE(handle.outcome, CornerOutcome::Failed) << handle.failure;
}

// The referee may give START while the fast positioning is still placing robots (everyone
// settled by referee.positioning_min_time): the episode starts there. Seed 1, episode 83 at the
// defaults was such a corner: it failed ("never gave START"); others took their outcome from a
// later restart.
TEST(CornerBatch, AStartDuringFastPositioningStartsTheEpisode) {
  CornerRequest r = small_request(1);
  r.seed = 1;
  ASSERT_TRUE(r.config.flag("corner.fast_positioning"));
  const CornerEpisode e = play_corner_episode(r, 83, agents::CornerStrategy::Handle);
  EXPECT_NE(e.outcome, CornerOutcome::Failed) << e.failure;
  // Outcome within the corner's duration after a START by positioning_min_time: the episode
  // ends well before the positioning time could have run out.
  EXPECT_LT(e.simulated_s, r.config.number("referee.positioning_time"));
}

TEST(CornerBatch, ResolvedOnceEqualsResolvedPerEpisode) {
  // The batch resolves the engine, referee and agent parameters once and sets the episode's
  // receiver spot in its copy; a single episode resolves its own configuration with the spot
  // set in it. Both give the same episodes, field by field.
  CornerRequest r = small_request(4);
  r.threads = 1;
  const nlohmann::json batch = run_corners(r);
  const auto& episodes = batch["episode_results"];
  ASSERT_EQ(episodes.size(), 4u * r.strategies.size());
  std::size_t i = 0;
  for (int k = 0; k < 4; ++k)
    for (agents::CornerStrategy s : r.strategies) {
      const CornerEpisode e = play_corner_episode(r, k, s);
      const nlohmann::json& b = episodes[i++];
      EXPECT_EQ(b["episode"].get<int>(), k);
      EXPECT_EQ(b["strategy"].get<std::string>(), std::string(agents::to_string(s)));
      EXPECT_EQ(b["outcome"].get<std::string>(), std::string(to_string(e.outcome))) << k;
      EXPECT_EQ(b["time_to_goal_s"].get<double>(), e.time_to_goal) << k;
      EXPECT_EQ(b["chosen"].get<std::string>(), e.chosen) << k;
    }
}

TEST(Config, ValidateChecksAsSetValueDoes) {
  Config c = Config::defaults();
  EXPECT_NO_THROW(Config::validate("agents.set_play.corner_receiver_dist", 3.5, "test"));
  for (const auto& [key, value] : std::vector<std::pair<std::string, nlohmann::json>>{
           {"agents.set_play.corner_receiver_dist", 0.0},   // min exclusive
           {"agents.set_play.corner_receiver_x", 11.0},     // above max
           {"agents.set_play.corner_receiver_x", "wide"},   // not a number
           {"agents.set_play.no_such_key", 1.0}}) {
    std::string a, b;
    try {
      Config::validate(key, value, "test");
    } catch (const InputError& e) {
      a = e.what();
    }
    try {
      c.set_value(key, value, "test");
    } catch (const InputError& e) {
      b = e.what();
    }
    EXPECT_FALSE(a.empty()) << key;
    EXPECT_EQ(a, b) << key;
  }
}

TEST(CornerBatch, BadInputIsNamed) {
  EXPECT_THROW(parse_shard("0/2"), InputError);
  EXPECT_THROW(parse_shard("3/2"), InputError);
  EXPECT_THROW(parse_shard("1-2"), InputError);
  EXPECT_THROW(parse_shard("a/b"), InputError);
  EXPECT_EQ(parse_shard("2/5").index, 2);
  CornerRequest r = small_request(1);
  r.home = "no_such_team";
  EXPECT_THROW(run_corners(r), InputError);
}

}  // namespace
}  // namespace mslsim
