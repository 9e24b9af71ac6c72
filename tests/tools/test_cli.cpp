// Exit codes and messages of the command line (docs/design.md §5): 0 success, 2 bad
// usage/config/input with the cause named, never a crash.
#include <cmath>
#include <fstream>
#include <utility>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "matches/config/config.h"
#include "tests/tools/cli_runner.h"

namespace mslsim::testing {
namespace {

bool contains(const std::string& text, const std::string& needle) {
  return text.find(needle) != std::string::npos;
}

TEST(Cli, HelpExitsZero) {
  EXPECT_EQ(run_mslsim("--help").exit_code, 0);
  for (const char* cmd : {"corners", "match", "sweep", "tune", "merge", "experiment", "solve",
                          "bench", "render", "config"}) {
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
  std::ofstream(log)
      << R"({"type":"header","schema":"mslsim.log/1","seed":1,"config":{},"field":{"length":22,"width":14,"border":1,"goal_width":2.4,"goal_depth":0.6,"penalty_area_depth":2.25,"penalty_area_width":6.9,"goal_area_depth":0.75,"goal_area_width":3.9,"penalty_mark":3.6,"centre_circle_radius":2,"corner_arc_radius":0.75}})"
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

namespace mslsim::testing {
namespace {

// (3.7)-(3.14) written out independently: rotate into the push frame, apply the printed model,
// rotate back.
std::pair<double, double> thesis_forward(double v1x, double v1y, double vrx, double vry, double phi,
                                         double en, double et) {
  const double c = std::cos(phi), s = std::sin(phi);
  const double v1xp = c * v1x - s * v1y, v1yp = c * v1y + s * v1x;
  const double vryp = c * vry + s * vrx;
  const double v2xp = et * v1xp, v2yp = en * (vryp - v1yp);
  return {c * v2xp + s * v2yp, c * v2yp - s * v2xp};
}

// A bad number names its option, the rule and the value, and is a usage error (exit 2); an
// unsigned seed spelled negative is not wrapped round to 2^64 - 1.
TEST(Cli, BadNumbersNameTheOptionTheRuleAndTheValue) {
  const std::pair<const char*, const char*> cases[] = {
      {"corners --threads -1", "--threads: must be >= 0, got -1"},
      {"corners --threads two", "--threads: must be a finite number, got 'two'"},
      {"corners --seed -1", "--seed: must be a whole number >= 0, got '-1'"},
      {"match --seed 1.5", "--seed: must be a whole number >= 0, got '1.5'"},
      {"experiment push-accuracy --trials 0", "--trials: must be > 0, got 0"},
      {"experiment push-accuracy --shot-distance 9", "--shot-distance: must be in [0.3, 5], got 9"},
      {"experiment push-accuracy --discard nan", "--discard: must be a finite number, got 'nan'"},
  };
  for (const auto& [args, message] : cases) {
    const auto r = run_mslsim(args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_TRUE(contains(r.err, message)) << args << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << args;
  }
}

TEST(CliSolve, DynamicPushReachesTheRequestedVelocity) {
  const auto r =
      run_mslsim("solve push --v1 -2,0.5 --v2 0.3,3 --model thesis --e-n 0.71 --e-t 0.8 --json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["schema"], "mslsim.solve.push/1");
  ASSERT_TRUE(j["feasible"].get<bool>());
  const auto [x, y] = thesis_forward(-2, 0.5, j["vr"][0], j["vr"][1], j["phi_s"], 0.71, 0.8);
  EXPECT_NEAR(x, 0.3, 1e-9);
  EXPECT_NEAR(y, 3.0, 1e-9);
}

TEST(CliSolve, BadArgumentsNameTheFlag) {
  auto r = run_mslsim("solve push --v1 1,x --v2 0,3");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "--v1")) << r.err;
  r = run_mslsim("solve push --v1 1,0,4 --v2 0,3");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "--v1")) << r.err;
  r = run_mslsim("solve push --v1 -1,0 --v2 nan,3");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "--v2")) << r.err;
  r = run_mslsim("solve trajectory --from 0,0,0,0 --to 1,0,0,0 --vmax -1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "--vmax")) << r.err;
  r = run_mslsim("solve trajectory --from 0,0,0 --to 1,0,0,0");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "--from")) << r.err;
}

TEST(CliSolve, FastestRestToRestIsTheBangBangTime) {
  // 3 m at amax 2.5 m/s^2 peaks at sqrt(3 * 2.5) = 2.74 m/s < vmax 5: T = 2 sqrt(d / a).
  const auto r = run_mslsim(
      "solve trajectory --from 0,0,0,0 --to 3,0,0,0 --vmax 5 --amax 2.5 --sample 0.01 --json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["schema"], "mslsim.solve.trajectory/1");
  EXPECT_TRUE(j["feasible"].get<bool>());
  const double T = 2.0 * std::sqrt(3.0 / 2.5);
  EXPECT_NEAR(j["duration"].get<double>(), T, 1e-6);
  const auto& samples = j["samples"];
  ASSERT_FALSE(samples.empty());
  EXPECT_NEAR(samples.front()["t"].get<double>(), 0.0, 1e-12);
  EXPECT_NEAR(samples.back()["t"].get<double>(), T, 1e-9);
  EXPECT_NEAR(samples.back()["x"].get<double>(), 3.0, 1e-6);
  for (const auto& s : samples)
    EXPECT_LE(std::hypot(s["vx"].get<double>(), s["vy"].get<double>()), 5.0 + 1e-9);
}

TEST(CliSolve, TooLittleTimeIsInfeasibleNotAnError) {
  const auto r = run_mslsim("solve trajectory --from 0,0,0,0 --to 3,0,0,0 --time 0.5 --json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j["feasible"].get<bool>());
  EXPECT_FALSE(j["reason"].get<std::string>().empty());
}

// Solve prints a table and writes JSON where --json says, as the other commands do.
TEST(CliSolve, PrintsATableAndJsonOnlyWhenAsked) {
  const std::string args = "solve push --v1 -2,0.5 --v2 0.3,3";
  auto r = run_mslsim(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "feasible        yes")) << r.out;
  EXPECT_TRUE(contains(r.out, "phi_s")) << r.out;
  EXPECT_FALSE(contains(r.out, "{")) << r.out;
  r = run_mslsim(args + " --json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(contains(r.err, "phi_s           ")) << r.err;  // the table moved to stderr
  const std::string path = tmp_path("solve_push.json");
  r = run_mslsim(args + " --json " + path);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "feasible")) << r.out;
  EXPECT_EQ(nlohmann::json::parse(slurp(path)), j);
  r = run_mslsim("solve trajectory --from 0,0,0,0 --to 3,0,0,0");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "solve trajectory")) << r.out;
  EXPECT_TRUE(contains(r.out, "     3.000     0.000     0.000     0.000"))
      << "the last sample, at rest at x = 3: " << r.out;
  EXPECT_FALSE(contains(r.out, "{")) << r.out;
}

// Commands that would ignore --threads refuse it as any unknown option.
TEST(Cli, CommandsOfOneThreadRefuseThreads) {
  for (const std::string cmd :
       {"match --half-duration 1", "solve push --v1 -1,0 --v2 0,1",
        "solve trajectory --from 0,0,0,0 --to 1,0,0,0", "experiment cor --speeds 2"}) {
    const auto r = run_mslsim(cmd + " --threads 2");
    EXPECT_EQ(r.exit_code, 2) << cmd;
    EXPECT_TRUE(contains(r.err, "--threads")) << cmd << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << cmd;
  }
  EXPECT_EQ(
      run_mslsim("experiment push-accuracy --trials 1 --threads 2 --json " + tmp_path("pa.json"))
          .exit_code,
      0);
}

// Without --json a summary, as every command prints one: the situations and the overall offset.
TEST(CliExperiment, PushAccuracyPrintsASummaryAndJsonOnlyWhenAsked) {
  const auto r = run_mslsim("experiment push-accuracy --trials 1 --threads 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "overall mean |offset|")) << r.out;
  EXPECT_FALSE(contains(r.out, "{")) << r.out;
  const auto piped = run_mslsim("experiment push-accuracy --trials 1 --threads 1 --json -");
  ASSERT_EQ(piped.exit_code, 0) << piped.err;
  EXPECT_EQ(nlohmann::json::parse(piped.out)["schema"], "mslsim.experiment.push_accuracy/1");
  EXPECT_TRUE(contains(piped.err, "overall mean |offset|")) << piped.err;
}

TEST(CliExperiment, CorMeasuresTheConfiguredCoefficients) {
  const auto r = run_mslsim(
      "experiment cor --speeds 2,3 --angle 30 --set impact.e_n=0.6 --set impact.e_t=0.7 --json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["schema"], "mslsim.experiment.cor/1");
  ASSERT_EQ(j["rows"].size(), 2u);
  for (const auto& row : j["rows"]) {
    EXPECT_NEAR(row["e_n"].get<double>(), 0.6, 0.01);
    EXPECT_NEAR(row["e_t"].get<double>(), 0.7, 0.01);
  }
}

}  // namespace
}  // namespace mslsim::testing

namespace mslsim::testing {
namespace {

TEST(CliMatches, MatchWritesALogThatRenders) {
  const std::string log = tmp_path("cli_match.log"), svg = tmp_path("cli_match.svg");
  auto r = run_mslsim("match --half-duration 3 --seed 4 --log " + log + " --json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["schema"], "mslsim.match/1");
  EXPECT_TRUE(j["score"].contains("home"));
  r = run_mslsim("render " + log + " --t 2 -o " + svg);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  r = run_mslsim("match --home nobody --half-duration 3");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "nobody")) << r.err;
}

TEST(CliMatches, CornersResultHasTheContractFields) {
  const auto r = run_mslsim("corners --episodes 2 --threads 1 --quiet --json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["schema"], "mslsim.corners/1");
  EXPECT_EQ(j["episodes"], 2);
  for (const char* s : {"push", "handle", "auto"}) {
    const auto& st = j["strategies"][s];
    EXPECT_EQ(st["episodes"], 2) << s;
    EXPECT_EQ(st["ci95"].size(), 2u);
    for (const char* o : {"goal", "saved", "blocked", "intercepted", "out", "timeout", "failed"})
      EXPECT_TRUE(st["outcomes"].contains(o)) << s << " " << o;
  }
  EXPECT_TRUE(j["strategies"]["auto"].contains("chosen"));
  EXPECT_EQ(j["paired"].size(), 3u);
  EXPECT_TRUE(j["timing"].contains("wall_s"));
  EXPECT_TRUE(j["timing"].contains("simulated_s"));
  auto bad = run_mslsim("corners --episodes -3");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_TRUE(contains(bad.err, "--episodes: must be >= 1, got -3")) << bad.err;
  bad = run_mslsim("corners --shard 3/2");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_TRUE(contains(bad.err, "--shard")) << bad.err;
}

// `corners` prints its table, and JSON only when asked: on stdout with --json -
// (the table then on stderr), into the file with --json F (the table on stdout).
TEST(CliMatches, CornersPrintTheirTableAndJsonOnlyWhenAsked) {
  const std::string args = "corners --episodes 1 --threads 1 --strategy handle";
  auto r = run_mslsim(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "strategy  episodes  goals")) << r.out;
  EXPECT_TRUE(contains(r.out, "handle")) << r.out;
  EXPECT_FALSE(contains(r.out, "{")) << r.out;
  EXPECT_FALSE(contains(r.err, "strategy  episodes")) << r.err;
  r = run_mslsim(args + " --json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["schema"], "mslsim.corners/1");
  EXPECT_TRUE(contains(r.err, "strategy  episodes  goals")) << r.err;
  const std::string path = tmp_path("corners_table.json");
  r = run_mslsim(args + " --json " + path);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "strategy  episodes  goals")) << r.out;
  EXPECT_FALSE(contains(r.out, "{")) << r.out;
  EXPECT_EQ(nlohmann::json::parse(slurp(path))["episodes"], 1);
  r = run_mslsim(args + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_TRUE(r.err.empty()) << r.err;
  // sweep and match the same way.
  r = run_mslsim("sweep --episodes 1 --threads 1 --param corner.duration=5");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "best (by auto success rate)")) << r.out;
  EXPECT_FALSE(contains(r.out, "{\n")) << r.out;
  r = run_mslsim("match --half-duration 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "s simulated in")) << r.out;
  EXPECT_FALSE(contains(r.out, "{")) << r.out;
  // Match shows its progress on stderr (at least its last line), --quiet nothing.
  EXPECT_TRUE(contains(r.err, "match: 4 of 4 s simulated")) << r.err;  // 2 x 1 s and the 2 s break
  EXPECT_TRUE(contains(r.err, "x real time, done in")) << r.err;
  r = run_mslsim("match --half-duration 1 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_TRUE(r.err.empty()) << r.err;
  // corners count situations and episodes.
  r = run_mslsim("corners --episodes 2 --threads 1 --strategy push,handle");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.err, "corners: 4 of 4 episodes (2 situations x 2 strategies)")) << r.err;
}

// The agents and matches benchmarks: every tick phase of MatchLoop's own ticks
// reported, ratios against the bare-Box2D floor of the same run.
TEST(Cli, BenchAgentsAndMatchesReportThePhasesAndTheFloor) {
  const std::string path = tmp_path("bench_agents_matches.json");
  const auto r = run_mslsim("bench --quick --only agents,matches --json " + path);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(path));
  EXPECT_EQ(j["schema"], "mslsim.bench/1");
  // A table per part on stdout, the JSON only in the file (docs/design.md §5: a short human
  // summary).
  EXPECT_TRUE(contains(r.out, "agents\n") && contains(r.out, "matches\n")) << r.out;
  EXPECT_FALSE(contains(r.out, "{")) << r.out;
  const auto& a = j["agents"];
  ASSERT_GT(a["box2d_step_us"].get<double>(), 0.0);
  for (const char* situation : {"corner", "match"}) {
    const auto& s = a[situation];
    for (const char* phase :
         {"observation", "agents_home", "agents_away", "engine_step", "referee", "logging"})
      EXPECT_GE(s["us_per_tick"][phase].get<double>(), 0.0) << situation << " " << phase;
    EXPECT_GT(s["us_per_tick"]["agents_home"].get<double>(), 0.0) << situation;
    EXPECT_GT(s["us_per_tick"]["engine_step"].get<double>(), 0.0) << situation;
    EXPECT_GT(s["agents_over_box2d"].get<double>(), 0.0) << situation;
    // One tick per configured step.
    const double per_second = 1.0 / Config::defaults().number("sim.dt");
    EXPECT_NEAR(s["ticks"].get<double>() / s["simulated_s"].get<double>(), per_second, 1.0)
        << situation;
  }
  EXPECT_GT(a["match"]["us_per_tick"]["logging"].get<double>(),
            0.0);  // the match logs, to /dev/null
  const auto& m = j["matches"];
  EXPECT_EQ(m["corner_episodes"].get<double>(), 6.0);  // 2 situations x 3 strategies
  for (const char* key :
       {"corner_episodes_per_s", "corner_stack_over_box2d", "match_stack_over_box2d",
        "box2d_simulated_s_per_wall_s", "corner_stack_simulated_s_per_wall_s",
        "projected_episodes_per_s_2_threads"})
    EXPECT_GT(m[key].get<double>(), 0.0) << key;
  EXPECT_GE(m["match_simulated_s"].get<double>(), 4.0);  // two halves of 2 s
}

}  // namespace
}  // namespace mslsim::testing
