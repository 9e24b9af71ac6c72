// replay, report and render at the command line: what they write, and exit 2 naming the file for
// input of the wrong kind (docs/design.md §5: the message names the file and what was expected).
#include <fstream>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/tools/cli_runner.h"

namespace mslsim::testing {
namespace {

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

const char* kTinyLog =
    R"({"type":"header","schema":"mslsim.log/1","seed":1,"config":{},"field":{"length":18,"width":12,"border":1.5}})"
    "\n"
    R"({"type":"frame","t":0.5,"play_mode":"play","ball":{"x":1,"y":2,"z":0,"vx":0,"vy":0,"vz":0},"robots":[{"team":"away","id":3,"x":0,"y":4,"theta":0,"role":"attacker_main","action":"dribble","has_ball":true}]})"
    "\n";

TEST(CliViewing, ReplayWritesOneSelfContainedPage) {
  const std::string log = tmp_path("viewing_tiny.log"), html = tmp_path("viewing_tiny.html");
  std::ofstream(log) << kTinyLog;
  const auto r = run_mslsim("replay " + log + " -o " + html);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string page = slurp(html);
  EXPECT_TRUE(contains(page, "<!DOCTYPE html>"));
  EXPECT_TRUE(contains(page, "id=\"mslsim-data\""));
  EXPECT_FALSE(contains(page, "<script src")) << "scripts are inline";
  EXPECT_FALSE(contains(page, "<link")) << "styles are inline";
  // The data: one frame, the robot at its place to 5 mm, the field of the header (18 x 12 m).
  const std::size_t start = page.find('>', page.find("id=\"mslsim-data\"")) + 1;
  const auto data =
      nlohmann::json::parse(page.substr(start, page.find("</script>", start) - start));
  EXPECT_EQ(data["format"], "mslsim.replay/1");
  EXPECT_EQ(data["frames"]["count"], 1);
  EXPECT_EQ(
      data["frames"]["robots"][0]["y"][0].get<double>() * data["units"]["position"].get<double>(),
      4.0);
  EXPECT_NEAR(data["view"]["u_max"].get<double>() - data["view"]["u_min"].get<double>(),
              18 + 2 * 1.5 + 0.6, 1e-9);
}

TEST(CliViewing, InputOfTheWrongKindIsExitTwoNamingTheFile) {
  const std::string result = tmp_path("viewing_result.json"), log = tmp_path("viewing_log.log");
  std::ofstream(result) << nlohmann::json{{"schema", "mslsim.corners/1"},
                                          {"strategies", nlohmann::json::object()}}
                               .dump(2);
  std::ofstream(log) << kTinyLog;
  for (const auto& cmd :
       std::vector<std::string>{"render " + result + " -o " + tmp_path("x.svg"),
                                "replay " + result + " -o " + tmp_path("x.html")}) {
    const auto r = run_mslsim(cmd);
    EXPECT_EQ(r.exit_code, 2) << cmd;
    EXPECT_TRUE(contains(r.err, result + "' line 1: not a match log")) << r.err;
    EXPECT_TRUE(contains(r.err, "mslsim.corners/1 result")) << r.err;
  }
  auto r = run_mslsim("report " + log + " -o " + tmp_path("x.html"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, log + "': it is a mslsim.log/1 log")) << r.err;
  std::ofstream(result) << nlohmann::json{{"schema", "mslsim.experiment.cor/1"}}.dump();
  r = run_mslsim("report " + result + " -o " + tmp_path("x.html"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "'mslsim.experiment.cor/1' is not one the report draws")) << r.err;
  r = run_mslsim("replay " + tmp_path("missing.log") + " -o " + tmp_path("x.html"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "missing.log': cannot be read")) << r.err;
  r = run_mslsim("replay " + log + " -o /nonexistent/dir/x.html");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "/nonexistent/dir/x.html")) << r.err;
}

TEST(CliViewing, RenderIsTheWorldTurnedWithALegend) {
  const std::string log = tmp_path("viewing_render.log");
  std::ofstream(log) << kTinyLog;
  const auto r = run_mslsim("render " + log + " --t 1 --scale 20 -o -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The away robot at (0, 4): u = 20 (4 + 9 + 1.5 + 0.3), v = 20 (0 + 6 + 1.5 + 0.3) is its
  // centre; its id is written there.
  EXPECT_TRUE(contains(r.out, "<text x=\"296.00\" y=\"156.00\"")) << r.out.substr(0, 400);
  EXPECT_TRUE(contains(r.out, "away (away) attacks"))
      << "the legend names each team and its direction";
  EXPECT_TRUE(contains(r.out, "home 0 \xE2\x80\x93 0 away")) << "the score";
  EXPECT_TRUE(contains(r.out, ">AM dribble</text>"));
}

}  // namespace
}  // namespace mslsim::testing
