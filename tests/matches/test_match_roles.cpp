// Roles are assigned dynamically with hysteresis so that they do not flicker, read back
// from a match log as a user would: every `role` event, and how long each robot kept the role it
// left; the same for the actions. A short match (two halves of 60 s) between the thesis' tuning and
// the push-averse team.
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <utility>

#include "matches/match/match_log.h"
#include "matches/match/match_runner.h"

namespace mslsim {
namespace {

// Every `kind` event (role or action) ends the robot's stint in what it left: how many stints
// there were, and how many were shorter than `limit` seconds.
std::pair<int, int> stints_of(const MatchLog& log, const std::string& kind, double limit) {
  std::map<std::pair<std::string, int>, double> since;
  int stints = 0, short_stints = 0;
  for (const auto& e : log.events) {
    if (e.value("kind", "") != kind) continue;
    const auto key = std::make_pair(e.at("team").get<std::string>(), e.at("id").get<int>());
    const double t = e.at("t").get<double>();
    if (since.count(key)) {
      ++stints;
      if (t - since[key] < limit) ++short_stints;
    }
    since[key] = t;
  }
  return {stints, short_stints};
}

TEST(MatchRoles, RolesDoNotFlickerAndEveryTeamKeepsOneKeeperAndOneAttackerMain) {
  MatchRequest r;
  r.config = Config::defaults();
  r.config.set_value("referee.half_duration", 60.0, "test");
  r.seed = 4;
  r.home = "thesis2013";
  r.away = "push_averse";
  r.log_path = std::string(MSLSIM_TEST_TMPDIR) + "/roles.log";
  play_match(r);
  const MatchLog log = read_match_log(*r.log_path);

  // Shorter than the worldmodel period (10 Hz): a flicker, not a decision.
  const auto [stints, short_stints] = stints_of(log, "role", 0.1);
  ASSERT_GT(stints, 20);  // the roles do change with the play
  EXPECT_LE(short_stints, stints / 50)
      << short_stints << " of " << stints << " roles kept less than 0.1 s";

  // Actions: a receive or a keeper save goes on for agents.roles.action_hold after its test last
  // held, and a robot standing at the edge of its own penalty area at STOP is not sent out again
  // each time its noisy position says "inside". Without these, about a fifth of all actions
  // lasted less than 50 ms (a full match at seed 1: 1799 of 7973; now 370 of 6487).
  const auto [actions, short_actions] = stints_of(log, "action", 0.05);
  ASSERT_GT(actions, 100);
  EXPECT_LE(short_actions, actions / 20)
      << short_actions << " of " << actions << " actions kept less than 50 ms";

  // In every frame of play: one goalkeeper and one attacker main per team with robots on the field.
  int frames_checked = 0;
  for (const auto& f : log.frames) {
    std::map<std::string, int> keepers, attackers, active;
    for (const auto& rb : f.at("robots")) {
      const std::string team = rb.at("team").get<std::string>();
      const std::string role = rb.value("role", "");
      if (role.empty()) continue;
      ++active[team];
      keepers[team] += role == "goalkeeper";
      attackers[team] += role == "attacker_main";
    }
    for (const auto& [team, n] : active) {
      if (n < 3) continue;
      EXPECT_EQ(keepers[team], 1) << "t " << f.at("t").get<double>() << " " << team;
      EXPECT_EQ(attackers[team], 1) << "t " << f.at("t").get<double>() << " " << team;
      ++frames_checked;
    }
  }
  EXPECT_GT(frames_checked, 100);
}

}  // namespace
}  // namespace mslsim
