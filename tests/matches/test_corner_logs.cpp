// A corner batch's --log-dir (matches/corners/corner_logs.h, docs/design.md §5c): logs that say
// which episode, strategy, teams and situation they are and end with their outcome; index.jsonl
// equal to the result; --log-only keeping exactly the logs asked for; --log-gz; a bad filter named.
#include <filesystem>
#include <map>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "matches/corners/corner_batch.h"
#include "matches/corners/corner_logs.h"
#include "matches/match/log_file.h"
#include "matches/match/match_log.h"
#include "matches/version.h"
#include "tests/matches/corner_test_requests.h"

namespace mslsim {
namespace {

using nlohmann::json;

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::path(MSLSIM_TEST_TMPDIR) / name;
  std::filesystem::remove_all(dir);
  return dir;
}

std::vector<json> read_index(const std::filesystem::path& file) {
  std::vector<json> out;
  LogLineReader r(file.string());
  for (std::string line; r.next(line);) out.push_back(json::parse(line));
  return out;
}

TEST(CornerLogs, EachLogNamesItsEpisodeAndEndsWithItsOutcome) {
  CornerRequest req = testing::small_corner_request(3);
  req.seed = 1;
  const auto dir = fresh_dir("corner_logs_all");
  req.log_dir = dir.string();
  const json result = run_corners(req);
  const auto index = read_index(dir / "index.jsonl");
  ASSERT_EQ(index.size(), result["episode_results"].size());
  for (std::size_t i = 0; i < index.size(); ++i) {
    const json& record = result["episode_results"][i];
    const json& line = index[i];
    for (const char* key : {"episode", "strategy", "outcome", "chosen", "time_to_goal_s"})
      EXPECT_EQ(line[key], record[key]) << key << " of line " << i;
    const std::string expected_file = "corner_" + std::to_string(record["episode"].get<int>()) +
                                      "_" + record["strategy"].get<std::string>() + ".log";
    ASSERT_EQ(line["file"], expected_file);
    const MatchLog log = read_match_log((dir / expected_file).string());
    EXPECT_EQ(log.header["episode"], record["episode"]);
    EXPECT_EQ(log.header["strategy"], record["strategy"]);
    EXPECT_EQ(log.header["situation"], record["situation"]);
    EXPECT_EQ(log.header["teams"], result["teams"]);
    EXPECT_EQ(log.header["version"], std::string(mslsim_version()));
    ASSERT_FALSE(log.events.empty());
    const json& last = log.events.back();
    EXPECT_EQ(last["kind"], "outcome");
    for (const char* key : {"episode", "strategy", "outcome", "chosen", "time_to_goal_s"})
      EXPECT_EQ(last[key], record[key]) << key << " of " << expected_file;
    EXPECT_DOUBLE_EQ(last["t"].get<double>(), log.summary["duration_s"].get<double>());
  }
}

TEST(CornerLogs, TheSituationIsWhereTheEpisodePutsTheBallAndTheSpot) {
  CornerRequest req = testing::small_corner_request(1);
  req.seed = 5;
  const auto dir = fresh_dir("corner_logs_situation");
  req.log_dir = dir.string();
  req.strategies = {agents::CornerStrategy::Handle};
  run_corners(req);
  const MatchLog log = read_match_log((dir / "corner_0_handle.log").string());
  const json& s = log.header["situation"];
  // The CORNER command placed the ball at the situation's corner spot, on its side.
  json placed;
  for (const auto& e : log.events)
    if (e["kind"] == "refbox" && e["command"] == "CORNER") placed = e["placed"];
  ASSERT_TRUE(placed.is_object());
  EXPECT_DOUBLE_EQ(placed["x"].get<double>(), s["ball"][0].get<double>());
  EXPECT_DOUBLE_EQ(placed["y"].get<double>(), s["ball"][1].get<double>());
  EXPECT_EQ(s["side"], s["ball"][0].get<double>() > 0 ? "right" : "left");
  EXPECT_EQ(s["corner_x_sign"].get<double>() > 0, s["ball"][0].get<double>() > 0);
  // The spot is receiver_dist before the away goal line, receiver_x towards the ball's side.
  const double half_length = 0.5 * log.header["field"]["length"].get<double>();
  EXPECT_NEAR(s["spot"][1].get<double>(), half_length - s["receiver_dist"].get<double>(), 1e-12);
  EXPECT_NEAR(s["spot"][0].get<double>(),
              s["corner_x_sign"].get<double>() * s["receiver_x"].get<double>(), 1e-12);
}

TEST(CornerLogs, LogOnlyKeepsTheLogsAskedForAndTheIndexListsThem) {
  CornerRequest req = testing::small_corner_request(6);
  req.seed = 1;
  const auto dir = fresh_dir("corner_logs_only");
  req.log_dir = dir.string();
  req.log_gzip = true;
  req.log_only = parse_corner_log_filter("strategy=push,strategy=auto,outcome=blocked");
  const json result = run_corners(req);
  std::set<std::string> expected;
  for (const auto& r : result["episode_results"])
    if ((r["strategy"] == "push" || r["strategy"] == "auto") && r["outcome"] == "blocked")
      expected.insert("corner_" + std::to_string(r["episode"].get<int>()) + "_" +
                      r["strategy"].get<std::string>() + ".log.gz");
  ASSERT_FALSE(expected.empty()) << "no blocked push or auto corner in 6: choose another seed";
  std::set<std::string> logs;
  for (const auto& f : std::filesystem::directory_iterator(dir))
    if (f.path().filename() != "index.jsonl") logs.insert(f.path().filename().string());
  EXPECT_EQ(logs, expected);
  std::set<std::string> listed;
  for (const auto& line : read_index(dir / "index.jsonl"))
    listed.insert(line["file"].get<std::string>());
  EXPECT_EQ(listed, expected);
  for (const auto& f : expected) {
    LogLineReader raw((dir / f).string());
    std::string first;
    ASSERT_TRUE(raw.next(first));
    EXPECT_TRUE(raw.compressed()) << f;
    EXPECT_EQ(read_match_log((dir / f).string()).events.back()["outcome"], "blocked");
  }
}

TEST(CornerLogs, AShardWritesItsOwnIndex) {
  EXPECT_EQ(corner_log_index_name({1, 1}), "index.jsonl");
  EXPECT_EQ(corner_log_index_name({2, 3}), "index.2-of-3.jsonl");
}

TEST(CornerLogs, FilterTermsAreParsedAndBadOnesNamed) {
  const CornerLogFilter f =
      parse_corner_log_filter("outcome=goal,strategy=push,outcome=saved,chosen=none");
  EXPECT_EQ(f.outcomes, (std::vector<std::string>{"goal", "saved"}));
  EXPECT_EQ(f.strategies, (std::vector<std::string>{"push"}));
  EXPECT_EQ(f.chosen, (std::vector<std::string>{"none"}));
  EXPECT_EQ(to_string(f), "strategy=push,outcome=goal,outcome=saved,chosen=none");
  EXPECT_TRUE(keeps_log(f, "push", "saved", "none"));
  EXPECT_FALSE(keeps_log(f, "auto", "saved", "none"));                     // another strategy
  EXPECT_FALSE(keeps_log(f, "push", "blocked", "none"));                   // another outcome
  EXPECT_FALSE(keeps_log(f, "push", "goal", "push"));                      // another choice
  EXPECT_TRUE(keeps_log(CornerLogFilter{}, "handle", "timeout", "pass"));  // no filter: every log
  EXPECT_TRUE(logs_strategy(f, "push"));
  EXPECT_FALSE(logs_strategy(f, "handle"));
  const auto error_of = [](const std::string& text) {
    try {
      parse_corner_log_filter(text);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error_of("outcome=gol").find("unknown outcome 'gol'"), std::string::npos)
      << error_of("outcome=gol");
  EXPECT_NE(error_of("team=home").find("unknown key 'team'"), std::string::npos);
  EXPECT_NE(error_of("strategy=").find("'strategy=' is not KEY=VALUE"), std::string::npos);
  EXPECT_NE(error_of("goal").find("'goal' is not KEY=VALUE"), std::string::npos);
  EXPECT_NE(error_of("outcome=goal,").find("'' is not KEY=VALUE"), std::string::npos);
  EXPECT_NE(error_of("").find("--log-only"), std::string::npos);
}

}  // namespace
}  // namespace mslsim
