// `corners --draws N --table F` and `analyze` as a user meets them: bad values are exit 2
// naming the option before any episode is played, a table with its header and a row per
// episode, a sweep with draws, and analyze's table and JSON.
#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "tests/tools/cli_runner.h"

namespace mslsim::testing {
namespace {

bool contains(const std::string& text, const std::string& needle) {
  return text.find(needle) != std::string::npos;
}

TEST(CliDraws, BadDrawsAreExitTwoNamingTheOption) {
  for (const char* v : {"0", "-1", "x", "1.5"}) {
    const auto r = run_mslsim(std::string("corners --episodes 1 --quiet --draws ") + v);
    EXPECT_EQ(r.exit_code, 2) << v;
    EXPECT_TRUE(contains(r.err, "--draws")) << v << ": " << r.err;
  }
  EXPECT_EQ(run_mslsim(
                "sweep --episodes 1 --quiet --param agents.skill_selector.hysteresis=0.1 --draws 0")
                .exit_code,
            2);
}

TEST(CliDraws, ATableThatCannotBeWrittenIsRefusedBeforeTheBatch) {
  const std::string missing = tmp_path("no_such_folder_for_tables/t.csv");
  const std::string result = tmp_path("draws_refused.json");
  std::filesystem::remove(result);
  const auto r =
      run_mslsim("corners --episodes 50 --threads 1 --table " + missing + " --json " + result);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "--table")) << r.err;
  EXPECT_TRUE(contains(r.err, "no_such_folder_for_tables")) << r.err;
  EXPECT_FALSE(contains(r.err, "corners: ")) << "no episode was to be played: " << r.err;
  EXPECT_FALSE(std::filesystem::exists(result));
}

TEST(CliDraws, TheTableHasARowPerEpisodeAndAnalyzeBinsThePairs) {
  const std::string table = tmp_path("draws_table.csv"), result = tmp_path("draws_result.json");
  const auto r = run_mslsim("corners --episodes 2 --draws 2 --threads 2 --quiet --table " + table +
                            " --json " + result);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream lines(slurp(table));
  std::string header, line;
  std::getline(lines, header);
  EXPECT_EQ(header.rfind("episode,draw,strategy,outcome,goal,chosen,receiver_x,", 0), 0u) << header;
  int rows = 0;
  while (std::getline(lines, line)) ++rows;
  EXPECT_EQ(rows, 2 * 2 * 3);
  const auto j = nlohmann::json::parse(slurp(result));
  EXPECT_EQ(j["draws"], 2);
  EXPECT_TRUE(j["selection"].contains("ev_oracle"));
  EXPECT_EQ(j["situations"].size(), 2u);

  const auto a = run_mslsim("analyze " + result + " --by receiver_line_dist --bins 2 --json -");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const auto an = nlohmann::json::parse(a.out);
  EXPECT_EQ(an["schema"], "mslsim.analysis/1");
  EXPECT_EQ(an["episodes"], 4);  // 2 situations x 2 draws, paired
  EXPECT_TRUE(contains(a.err, "paired episodes")) << a.err;
  const auto bad = run_mslsim("analyze " + result + " --by no_such_feature");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_TRUE(contains(bad.err, "no_such_feature")) << bad.err;
  EXPECT_EQ(run_mslsim("analyze " + tmp_path("no_such_result.json") + " --by d_s").exit_code, 2);
}

}  // namespace
}  // namespace mslsim::testing
