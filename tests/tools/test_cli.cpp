// Exit codes and messages of the command line (DESIGN §5): 0 success, 2 bad usage/config/input
// with the cause named, never a crash.
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "matches/config.h"
#include "tests/tools/cli_runner.h"

namespace mslsim::testing {
namespace {

bool contains(const std::string& text, const std::string& needle) { return text.find(needle) != std::string::npos; }

TEST(Cli, HelpExitsZero) {
  EXPECT_EQ(run_mslsim("--help").exit_code, 0);
  for (const char* cmd : {"corners", "match", "sweep", "merge", "experiment", "solve", "bench", "render", "config"}) {
    const auto r = run_mslsim(std::string(cmd) + " --help");
    EXPECT_EQ(r.exit_code, 0) << cmd << ": " << r.err;
    EXPECT_TRUE(contains(r.out, "Usage")) << cmd;
  }
}

TEST(Cli, NoOrUnknownCommandIsUsageError) {
  EXPECT_EQ(run_mslsim("").exit_code, 2);
  const auto r = run_mslsim("fly");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "fly")) << r.err;
}

TEST(Cli, ConfigDumpIsTheResolvedDefaults) {
  const auto r = run_mslsim("config dump");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out), Config::defaults().to_json());
}

TEST(Cli, ConfigDumpAppliesFilesThenSets) {
  const std::string path = tmp_path("files_then_sets.json");
  std::ofstream(path) << R"({"corner": {"duration": 8}, "log": {"rate_hz": 4}})";
  const auto r = run_mslsim("config dump --config " + path + " --set corner.duration=9");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_DOUBLE_EQ(j["corner"]["duration"].get<double>(), 9.0);
  EXPECT_DOUBLE_EQ(j["log"]["rate_hz"].get<double>(), 4.0);
}

TEST(Cli, ConfigDescribeListsUnitAndSource) {
  const auto r = run_mslsim("config dump --describe");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.contains("corner.duration"));
  EXPECT_EQ(j["corner.duration"]["unit"], "s");
  EXPECT_FALSE(j["corner.duration"]["source"].get<std::string>().empty());
}

TEST(Cli, BadConfigurationIsExitTwoWithTheCause) {
  auto r = run_mslsim("config dump --set corner.duraton=3");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "did you mean 'corner.duration'")) << r.err;
  r = run_mslsim("config dump --set corner.duration=nan");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "NaN")) << r.err;
  r = run_mslsim("config dump --set corner.duration=-3");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "corner.duration")) << r.err;
  r = run_mslsim("config dump --config /nonexistent.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "/nonexistent.json")) << r.err;
  const std::string bad = tmp_path("bad.json");
  std::ofstream(bad) << "{\n\"corner\": {\n\"duration\": 3,\n\"x\": 1}}";
  r = run_mslsim("config dump --config " + bad);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "line 4")) << r.err;
  EXPECT_TRUE(r.out.empty()) << "nothing printed on error";
}

TEST(Cli, RenderDrawsAFrameAndRejectsATruncatedLog) {
  const std::string log = tmp_path("tiny.log");
  std::ofstream(log) << R"({"type":"header","schema":"mslsim.log/1","seed":1,"config":{},"field":{"length":22,"width":14,"border":1,"goal_width":2.4,"goal_depth":0.6,"penalty_area_depth":2.25,"penalty_area_width":6.9,"goal_area_depth":0.75,"goal_area_width":3.9,"penalty_mark":3.6,"centre_circle_radius":2,"corner_arc_radius":0.75}})"
                     << "\n"
                     << R"({"type":"frame","t":0.5,"play_mode":"play","ball":{"x":1,"y":2,"z":0.4,"vx":0,"vy":0,"vz":0},"robots":[{"team":"home","id":1,"x":0,"y":-10,"theta":1.57,"vx":0,"vy":0,"omega":0,"role":"goalkeeper","action":"move_to","has_ball":false}]})"
                     << "\n";
  const std::string svg = tmp_path("tiny.svg");
  auto r = run_mslsim("render " + log + " --t 1 -o " + svg);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string text = slurp(svg);
  EXPECT_TRUE(contains(text, "<svg")) << text.substr(0, 100);
  EXPECT_TRUE(contains(text, "z=0.40 m"));
  EXPECT_TRUE(contains(text, "goalkeeper"));
  std::ofstream(log, std::ios::app) << R"({"type":"frame","t":0.6,"ball")";
  r = run_mslsim("render " + log + " --t 1 -o " + svg);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "line 3")) << r.err;
  r = run_mslsim("render " + log + " --t -1 -o " + svg);
  EXPECT_EQ(r.exit_code, 2);
}

}  // namespace
}  // namespace mslsim::testing
