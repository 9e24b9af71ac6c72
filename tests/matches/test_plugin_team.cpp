// Plugin teams (docs/plugins.md, matches/plugin/): a team file's "plugin" is loaded and checked,
// a missing file, a file that is not a plugin and a plugin of another ABI version are refused
// naming the team file and the plugin; out-of-range commands are clamped with a logged
// plugin_clamp event naming the team and the robot; the examples' teams play.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "matches/config/team_file.h"
#include "matches/corners/corner_batch.h"
#include "matches/match/log_tables.h"
#include "matches/match/match_runner.h"
#include "matches/plugin/plugin_team.h"
#include "tests/agents/test_random.h"

using namespace mslsim;

namespace {

std::string tmp(const std::string& name) {
  return std::string(MSLSIM_TEST_TMPDIR) + "/plugin_" + name;
}

std::string team_file(const std::string& name, const std::string& plugin) {
  const std::string path = tmp(name + ".json");
  std::ofstream(path) << R"({"name": ")" << name << R"(", "extends": "thesis2013", "plugin": ")"
                      << plugin << "\"}\n";
  return path;
}

std::string refusal(const std::string& team) {
  try {
    load_team(team, Config::defaults());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

TEST(PluginTeam, AMissingFileANonPluginAndAnotherAbiVersionAreRefusedNamingThem) {
  const std::string missing = team_file("missing", "no_such_plugin.so");
  std::string m = refusal(missing);
  EXPECT_TRUE(has(m, missing) && has(m, "no_such_plugin.so") && has(m, "no such file")) << m;

  std::ofstream(tmp("text.so")) << "not a shared library\n";
  const std::string text = team_file("text", "plugin_text.so");  // relative to the team file
  m = refusal(text);
  EXPECT_TRUE(has(m, text) && has(m, tmp("text.so")) && has(m, "not a shared library")) << m;

  const std::string wrong = team_file("wrong", WRONG_ABI_PLUGIN);
  m = refusal(wrong);
  EXPECT_TRUE(has(m, wrong) && has(m, WRONG_ABI_PLUGIN) && has(m, "ABI version 99")) << m;

  std::ofstream(tmp("bad_field.json")) << R"({"name": "x", "plugin": 3})";
  m = refusal(tmp("bad_field.json"));
  EXPECT_TRUE(has(m, "\"plugin\" must name a shared library")) << m;
}

// Property: clamp_command gives the value inside [lo, hi] unchanged and unflagged, the nearest
// bound outside it, and 0 (then bounded) for NaN, flagged.
TEST(PluginTeam, CommandsAreClampedIntoTheirRange) {
  agents::test::Noise n(5);
  for (int k = 0; k < 1000; ++k) {
    const double lo = n.uniform(-5, 0), hi = n.uniform(0, 5), v = n.uniform(-10, 10);
    bool flagged = true;
    const double c = clamp_command(v, lo, hi, flagged);
    if (v >= lo && v <= hi) {
      EXPECT_EQ(c, v);
      EXPECT_FALSE(flagged);
    } else {
      EXPECT_EQ(c, v < lo ? lo : hi);
      EXPECT_TRUE(flagged);
    }
  }
  bool flagged = false;
  EXPECT_EQ(clamp_command(std::numeric_limits<double>::quiet_NaN(), 1.0, 2.0, flagged), 1.0);
  EXPECT_TRUE(flagged);
}

TEST(PluginTeam, OutOfRangeCommandsAreClampedAndLoggedNamingTheTeamAndTheRobot) {
  MatchRequest r;
  r.config = Config::defaults();
  r.config.set_value("referee.half_duration", 1.0, "test");
  r.seed = 2;
  r.home = "thesis2013";
  r.away = team_file("wild", WILD_PLUGIN);
  r.log_path = tmp("wild.log");
  play_match(r);
  const LogTables t = read_log_tables(*r.log_path);
  const auto& e = t.events;
  std::size_t field = 0, value = 0, to = 0;
  for (std::size_t c = 0; c < e.field_names.size(); ++c) {
    if (e.field_names[c] == "field") field = c;
    if (e.field_names[c] == "value") value = c;
    if (e.field_names[c] == "to") to = c;
  }
  int nan_vx = 0, omega = 0, kick = 0;
  const double max_omega = r.config.number("robot.max_omega"),
               max_kick = r.config.number("robot.max_kick_speed");
  for (std::size_t i = 0; i < e.t_ms.size(); ++i) {
    if (e.kind.names[static_cast<std::size_t>(e.kind.codes[i])] != "plugin_clamp") continue;
    EXPECT_EQ(e.team.names[static_cast<std::size_t>(e.team.codes[i])], "away");
    const std::string f = e.fields[field][i];
    if (f == "vx") {
      EXPECT_EQ(e.id[i], 2);
      EXPECT_TRUE(e.fields[value][i].is_null());
      EXPECT_EQ(e.fields[to][i].get<double>(), 0.0);
      ++nan_vx;
    } else if (f == "omega") {
      EXPECT_EQ(e.id[i], 3);
      EXPECT_EQ(e.fields[value][i].get<double>(), 100.0);
      EXPECT_EQ(e.fields[to][i].get<double>(), max_omega);
      ++omega;
    } else if (f == "kick_speed") {
      EXPECT_EQ(e.fields[to][i].get<double>(), max_kick);
      ++kick;
    } else {
      ADD_FAILURE() << "clamped " << f;
    }
  }
  // Every strategy tick of the plugin clamps each of the three.
  EXPECT_GT(nan_vx, 100);
  EXPECT_EQ(omega, nan_vx);
  EXPECT_EQ(kick, nan_vx);
}

// The example team plays a match against thesis2013: its robots move off their starting places
// and its keeper stays near its own goal.
TEST(PluginTeam, TheExampleStrikerTeamPlaysAMatch) {
  MatchRequest r;
  r.config = Config::defaults();
  r.config.set_value("referee.half_duration", 30.0, "test");
  r.seed = 3;
  r.home = std::string(EXAMPLES_DIR) + "/striker_team.json";
  r.away = "thesis2013";
  r.log_path = tmp("striker.log");
  const nlohmann::json result = play_match(r);
  EXPECT_EQ(result["teams"]["home"]["name"], "striker");
  const LogTables t = read_log_tables(*r.log_path);
  const auto& rb = t.robots;
  double moved = 0.0, keeper_far = 0.0;
  const double half_length = 0.5 * t.header["field"]["length"].get<double>();
  for (std::size_t i = 0; i < rb.t_ms.size(); ++i) {
    if (rb.team.names[static_cast<std::size_t>(rb.team.codes[i])] != "home") continue;
    moved = std::max(moved, std::hypot(rb.vx[i], rb.vy[i]));
    if (rb.id[i] == 1 && rb.t_ms[i] > 10000)
      keeper_far = std::max(keeper_far, rb.y[i] + half_length);
  }
  EXPECT_GT(moved, 0.5);       // m/s: the team drives
  EXPECT_LT(keeper_far, 3.0);  // m from its goal line
}

// The corner-selector plugin replaces only auto's choice: each auto episode plays the plugin's
// rule applied to the decision it was given (push when push_rank > 0 and >= 0.8 pass_rank).
TEST(PluginTeam, TheCornerSelectorPluginChoosesAutosPlay) {
  CornerRequest r;
  r.config = Config::defaults();
  r.seed = 4;
  r.episodes = 4;
  r.threads = 2;
  r.strategies = {agents::CornerStrategy::Auto};
  r.home = std::string(EXAMPLES_DIR) + "/corner_selector.json";
  const nlohmann::json result = run_corners(r);
  int decided = 0;
  for (const auto& e : result["episode_results"]) {
    if (!e.contains("decision")) continue;
    const auto& d = e["decision"];
    const bool push = d["push_rank"].get<double>() > 0.0 &&
                      d["push_rank"].get<double>() >= 0.8 * d["pass_rank"].get<double>();
    EXPECT_EQ(d["chosen"], push ? "push" : "pass") << e.dump();
    ++decided;
  }
  EXPECT_GT(decided, 0);
}
