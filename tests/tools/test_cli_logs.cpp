// Logs and results on the command line (docs/design.md §5c): a name ending in .gz is gzip for
// match --log, corners --log-gz and --json, and every reader (render, replay, report, merge) takes
// it; corners --log-only keeps the logs asked for, with their index; the binary names its version.
#include <filesystem>
#include <regex>
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "matches/match/log_file.h"
#include "matches/match/match_log.h"
#include "tests/tools/cli_runner.h"

namespace mslsim {
namespace {

using nlohmann::json;
using testing::run_mslsim;
using testing::tmp_path;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// The file's first two bytes are gzip's magic number.
bool is_gzip_file(const std::string& path) {
  const std::string head = testing::slurp(path).substr(0, 2);
  return head.size() == 2 && static_cast<unsigned char>(head[0]) == 0x1f &&
         static_cast<unsigned char>(head[1]) == 0x8b;
}

TEST(CliLogs, AMatchLogNamedGzIsGzipWithTheSameLinesAndReadsBack) {
  const std::string plain = tmp_path("cli_logs_match.log"),
                    packed = tmp_path("cli_logs_match.log.gz");
  ASSERT_EQ(run_mslsim("match --half-duration 5 --seed 4 --log " + plain).exit_code, 0);
  auto r = run_mslsim("match --half-duration 5 --seed 4 --log " + packed + " --json " +
                      tmp_path("cli_logs_match.json.gz"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(is_gzip_file(packed));
  EXPECT_FALSE(is_gzip_file(plain));
  EXPECT_TRUE(is_gzip_file(tmp_path("cli_logs_match.json.gz")));
  const MatchLog a = read_match_log(plain), b = read_match_log(packed);
  EXPECT_EQ(a.header, b.header);
  EXPECT_EQ(a.frames, b.frames);
  EXPECT_EQ(a.events, b.events);
  EXPECT_EQ(a.summary, b.summary);
  r = run_mslsim("render " + packed + " --t 3 -o " + tmp_path("cli_logs_match.svg"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  r = run_mslsim("replay " + packed + " -o " + tmp_path("cli_logs_match.html"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST(CliLogs, CornerLogsGzipAResultGzipAndTheirReaders) {
  const std::string dir = tmp_path("cli_logs_corners"),
                    result = tmp_path("cli_logs_corners.json.gz");
  std::filesystem::remove_all(dir);
  auto r = run_mslsim("corners --episodes 2 --threads 2 --quiet --log-dir " + dir +
                      " --log-gz --json " + result);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(is_gzip_file(result));
  const json j = json::parse(*read_whole_file(result));
  std::set<std::string> files;
  LogLineReader index(dir + "/index.jsonl");
  for (std::string line; index.next(line);)
    files.insert(json::parse(line)["file"].get<std::string>());
  EXPECT_EQ(files.size(), j["episode_results"].size());
  for (const auto& f : files) {
    EXPECT_TRUE(f.ends_with(".log.gz")) << f;
    EXPECT_TRUE(is_gzip_file(dir + "/" + f)) << f;
  }
  r = run_mslsim("replay " + dir + "/corner_1_auto.log.gz -o " + tmp_path("cli_logs_corner.html"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  r = run_mslsim("report " + result + " -o " + tmp_path("cli_logs_report.html"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  r = run_mslsim("merge " + result + " --json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json::parse(r.out)["episode_results"], j["episode_results"]);
}

TEST(CliLogs, LogOnlyKeepsThePushGoalsAndABadFilterIsNamed) {
  const std::string dir = tmp_path("cli_logs_only"), result = tmp_path("cli_logs_only.json");
  std::filesystem::remove_all(dir);
  auto r = run_mslsim("corners --episodes 8 --seed 1 --threads 2 --quiet --log-dir " + dir +
                      " --log-only outcome=goal,strategy=push --json " + result);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(testing::slurp(result));
  std::set<std::string> expected, present;
  for (const auto& e : j["episode_results"])
    if (e["strategy"] == "push" && e["outcome"] == "goal")
      expected.insert("corner_" + e["episode"].dump() + "_push.log");
  ASSERT_FALSE(expected.empty()) << "no push goal in 8 corners of seed 1: choose another seed";
  for (const auto& f : std::filesystem::directory_iterator(dir))
    present.insert(f.path().filename().string());
  expected.insert("index.jsonl");
  EXPECT_EQ(present, expected);
  for (const auto& bad :
       {std::string("outcome=gool"), std::string("team=home"), std::string("strategy")}) {
    r = run_mslsim("corners --episodes 1 --quiet --log-dir " + dir + "_bad --log-only " + bad);
    EXPECT_EQ(r.exit_code, 2) << bad;
    EXPECT_TRUE(contains(r.err, "--log-only '" + bad + "'")) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "_bad")) << "nothing written for a bad filter";
  }
  r = run_mslsim("corners --episodes 1 --quiet --log-gz");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "--log-gz needs --log-dir")) << r.err;
}

TEST(CliLogs, TheBinaryNamesItsVersionAsLogsAndResultsDo) {
  const auto r = run_mslsim("--version");
  ASSERT_EQ(r.exit_code, 0);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      r.out, m, std::regex(R"(mslsim (0\.1\.0\+(g[0-9a-f]{12}(\.dirty)?|unknown)))")))
      << r.out;
  const std::string log = tmp_path("cli_logs_version.log");
  ASSERT_EQ(run_mslsim("match --half-duration 1 --log " + log).exit_code, 0);
  EXPECT_EQ(read_match_log(log).header["version"], m[1].str());
}

}  // namespace
}  // namespace mslsim
