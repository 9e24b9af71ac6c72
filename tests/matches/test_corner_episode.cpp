// One corner episode (matches/corners/corner_episode.h): one corner from CORNER to its end, the
// same situation for every strategy, START during fast positioning, the batch's resolved parameters
// equal to an episode's own.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "matches/corners/corner_batch.h"
#include "tests/matches/corner_test_requests.h"
#include "matches/corners/corner_episode.h"

namespace mslsim {
namespace {

using testing::small_corner_request;

// Every episode is one corner: one CORNER, one START (it may come while fast positioning still
// places the robots, which must then stop), and the end at most corner.duration after START.
// A START missed during fast positioning once let episodes run on into a second corner.
TEST(CornerEpisode, IsOneCornerFromStartToItsEnd) {
  CornerRequest req = small_corner_request(0);
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "mslsim_test_one_corner";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  req.log_dir = dir.string();
  const double duration = req.config.number("corner.duration");
  for (int k = 0; k < 12; ++k)
    for (agents::CornerStrategy s : req.strategies) {
      const CornerEpisode e = play_corner_episode(req, k, s);
      EXPECT_NE(e.outcome, CornerOutcome::Failed) << k << " " << e.failure;
      std::ifstream log(
          dir / ("corner_" + std::to_string(k) + "_" + std::string(agents::to_string(s)) + ".log"));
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

TEST(CornerEpisode, PairedEpisodesShareTheirSituation) {
  // The same episode under two strategies starts from the same poses: its CORNER event's robots.
  CornerRequest r = small_corner_request(1);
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
TEST(CornerEpisode, AStartDuringFastPositioningStartsTheEpisode) {
  CornerRequest r = small_corner_request(1);
  r.seed = 1;
  ASSERT_TRUE(r.config.flag("corner.fast_positioning"));
  const CornerEpisode e = play_corner_episode(r, 83, agents::CornerStrategy::Handle);
  EXPECT_NE(e.outcome, CornerOutcome::Failed) << e.failure;
  // Outcome within the corner's duration after a START by positioning_min_time: the episode
  // ends well before the positioning time could have run out.
  EXPECT_LT(e.simulated_s, r.config.number("referee.positioning_time"));
}

TEST(CornerEpisode, ResolvedOnceEqualsResolvedPerEpisode) {
  // The batch resolves the engine, referee and agent parameters once and sets the episode's
  // receiver spot in its copy; a single episode resolves its own configuration with the spot
  // set in it. Both give the same episodes, field by field.
  CornerRequest r = small_corner_request(4);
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
      // A time only for a goal (null otherwise).
      if (e.outcome == CornerOutcome::Goal)
        EXPECT_EQ(b["time_to_goal_s"].get<double>(), e.time_to_goal) << k;
      else
        EXPECT_TRUE(b["time_to_goal_s"].is_null()) << k;
      EXPECT_EQ(b["situation"], e.situation) << k;
      EXPECT_EQ(b["chosen"].get<std::string>(), e.chosen) << k;
    }
}

}  // namespace
}  // namespace mslsim

namespace mslsim {
namespace {

// The robots at an episode's CORNER command, read from its log.
nlohmann::json corner_robots(const std::filesystem::path& log_path) {
  std::ifstream log(log_path);
  for (std::string line; std::getline(log, line);) {
    const nlohmann::json j = nlohmann::json::parse(line);
    if (j.value("kind", "") == "refbox" && j["command"] == "CORNER") return j["robots"];
  }
  return nullptr;
}

// Another noise draw (corner.noise_draw) plays the same situations: every robot where it was at
// the CORNER command; the noise, and so some outcomes, differ.
TEST(CornerEpisode, AnotherNoiseDrawKeepsTheSituations) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "mslsim_test_noise_draw";
  std::filesystem::remove_all(dir);
  CornerRequest a = testing::small_corner_request(0);
  a.log_dir = (dir / "a").string();
  CornerRequest b = a;
  b.log_dir = (dir / "b").string();
  b.config.set_value("corner.noise_draw", 1, "test");
  std::filesystem::create_directories(*a.log_dir);
  std::filesystem::create_directories(*b.log_dir);
  int differ = 0;
  for (int k = 0; k < 8; ++k) {
    const CornerEpisode ea = play_corner_episode(a, k, agents::CornerStrategy::Handle);
    const CornerEpisode eb = play_corner_episode(b, k, agents::CornerStrategy::Handle);
    const std::string name = "corner_" + std::to_string(k) + "_handle.log";
    const nlohmann::json ra = corner_robots(dir / "a" / name), rb = corner_robots(dir / "b" / name);
    ASSERT_FALSE(ra.is_null());
    EXPECT_EQ(ra, rb) << "episode " << k;
    differ += ea.outcome != eb.outcome || ea.time_to_goal != eb.time_to_goal ||
              ea.simulated_s != eb.simulated_s;
  }
  EXPECT_GT(differ, 0);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace mslsim
