// The team agent (agents/agents.h TeamAgent) from outside, fed vision frames and RefBox commands
// without an engine: robots are in play while they have frames; one goalkeeper (robot 1) and
// one attacker main; STOP stands every robot still; at a kick-off every robot positions in its own
// half and the opponents of the kicking team outside the centre circle (MSL rules, docs/design.md
// §3b); and the away team, given the same situation turned by pi (docs/design.md §2), drives
// exactly as the home team does.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "agents/agents.h"
#include "agents/attacker_main.h"
#include "agents/corner_receiver.h"
#include "agents/restart_taker.h"

using namespace mslsim;
using namespace mslsim::agents;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kFrame = 0.015;  // s between vision frames (about 68 Hz)
constexpr double kStep = 0.005;   // s between ticks (the match's sim.dt)

// A still situation in the global frame, described for the home team: its robots, the away
// robots and the ball.
struct Situation {
  std::array<Pose, kRobotsPerTeam> home{{{0.0, -10.5, kPi / 2},
                                         {1.5, -1.0, kPi / 2},
                                         {-3.0, 2.0, 1.2},
                                         {2.5, -6.0, kPi / 2},
                                         {-2.0, -5.5, 1.9}}};
  std::vector<Vec2> away{{0.5, 4.0}, {-1.0, 1.5}, {3.0, -2.0}, {0.2, 10.4}};
  Vec2 ball{0.8, 0.3};
  std::array<bool, kRobotsPerTeam> seen{true, true, true, true, true};

  // The same situation turned by pi about the centre spot, the teams' names swapped.
  Situation turned() const {
    Situation s = *this;
    for (Pose& r : s.home) r = {-r.x, -r.y, r.theta + kPi};
    for (Vec2& a : s.away) a = {-a.x, -a.y};
    s.ball = {-ball.x, -ball.y};
    return s;
  }
};

// Robot `id`'s exact frame (no noise) of `team` playing the situation's home side.
Observation frame(const Situation& s, Team team, int id, double t) {
  Observation o;
  o.t_capture = t;
  o.team = team;
  o.id = id;
  o.self = s.home[id - 1];
  o.ball_seen = true;
  o.ball = s.ball;
  for (int j = 1; j <= kRobotsPerTeam; ++j)
    if (j != id && s.seen[j - 1])
      o.robots.push_back({team, j, s.home[j - 1].x, s.home[j - 1].y, s.home[j - 1].theta});
  for (int k = 0; k < static_cast<int>(s.away.size()); ++k)
    o.robots.push_back({other(team), k + 1, s.away[k].x, s.away[k].y, 0.0});
  return o;
}

AgentParams params() {
  AgentParams p;
  p.worldmodel.packet_loss = 0.0;  // the one random draw of a team agent
  return p;
}

// Plays `agent` on the still situation from `t0` for `duration`; returns the last commands.
std::array<DriveCommand, kRobotsPerTeam> play(
    TeamAgent& agent, const Situation& s, double t0, double duration,
    std::vector<std::array<DriveCommand, kRobotsPerTeam>>* all = nullptr) {
  std::array<DriveCommand, kRobotsPerTeam> cmd{};
  double next_frame = t0;
  const int steps = static_cast<int>(std::lround(duration / kStep));
  for (int k = 0; k <= steps; ++k) {
    const double t = t0 + k * kStep;
    if (t + 1e-12 >= next_frame) {
      next_frame += kFrame;
      for (int id = 1; id <= kRobotsPerTeam; ++id)
        if (s.seen[id - 1]) agent.on_observation(frame(s, agent.team(), id, t));
    }
    cmd = agent.tick(t);
    if (all) all->push_back(cmd);
  }
  return cmd;
}

bool still(const DriveCommand& c) {
  return c.vx == 0.0 && c.vy == 0.0 && c.omega == 0.0 && !c.kick;
}

}  // namespace

// A robot is in play while it has vision frames (agents.worldmodel.robot_timeout); one without
// them gets no role, does nothing and is commanded to stand.
TEST(TeamAgent, RobotsAreInPlayWhileTheyHaveFrames) {
  const AgentParams p = params();
  TeamAgent agent(Team::Home, p, kFieldMsl2024, 1);
  const auto before = agent.tick(0.0);
  for (int id = 1; id <= kRobotsPerTeam; ++id) {
    EXPECT_FALSE(agent.status(id).active) << id;
    EXPECT_TRUE(still(before[id - 1])) << id;
  }
  Situation s;
  s.seen[4] = false;
  const auto cmd = play(agent, s, 0.0, 0.3);
  for (int id = 1; id <= 4; ++id) {
    EXPECT_TRUE(agent.status(id).active) << id;
    EXPECT_TRUE(agent.status(id).role.has_value()) << id;
  }
  EXPECT_FALSE(agent.status(5).active);
  EXPECT_FALSE(agent.status(5).role.has_value());
  EXPECT_EQ(agent.status(5).action, ActionKind::Idle);
  EXPECT_TRUE(still(cmd[4]));
  // Frames stop: after the timeout nobody is in play.
  const double quiet = 0.3 + p.worldmodel.robot_timeout + 0.05;
  agent.tick(quiet);
  for (int id = 1; id <= kRobotsPerTeam; ++id) EXPECT_FALSE(agent.status(id).active) << id;
}

// In play the configured keeper (agents.roles.goalkeeper_id = 1) keeps goal and exactly one
// robot is attacker main; the first tick reports every robot's role as a decision.
TEST(TeamAgent, OneKeeperAndOneAttackerMain) {
  const AgentParams p = params();
  TeamAgent agent(Team::Home, p, kFieldMsl2024, 1);
  Situation s;
  agent.on_observation(frame(s, Team::Home, 1, 0.0));
  for (int id = 2; id <= kRobotsPerTeam; ++id) agent.on_observation(frame(s, Team::Home, id, 0.0));
  agent.tick(0.0);
  int role_events = 0;
  for (const DecisionEvent& e : agent.decisions())
    if (e.kind == DecisionEvent::Kind::Role) {
      ++role_events;
      EXPECT_EQ(e.from, "") << e.id;
      EXPECT_EQ(e.to, role_name(agent.status(e.id))) << e.id;
    }
  EXPECT_EQ(role_events, kRobotsPerTeam);
  play(agent, s, kStep, 0.5);
  ASSERT_TRUE(agent.status(1).role.has_value());
  EXPECT_EQ(*agent.status(1).role, Role::Goalkeeper);
  int attackers = 0, keepers = 0;
  for (int id = 1; id <= kRobotsPerTeam; ++id) {
    const RobotStatus st = agent.status(id);
    ASSERT_TRUE(st.role.has_value()) << id;
    attackers += *st.role == Role::AttackerMain ? 1 : 0;
    keepers += *st.role == Role::Goalkeeper ? 1 : 0;
  }
  EXPECT_EQ(attackers, 1);
  EXPECT_EQ(keepers, 1);
}

// STOP: every robot stands still, its kicker unarmed, until the next command.
TEST(TeamAgent, StopStandsEveryRobotStill) {
  TeamAgent agent(Team::Home, params(), kFieldMsl2024, 1);
  Situation s;
  play(agent, s, 0.0, 0.3);
  agent.on_refbox({RefboxCommandKind::Stop, std::nullopt, {}, 0.3});
  std::vector<std::array<DriveCommand, kRobotsPerTeam>> all;
  play(agent, s, 0.3 + kStep, 0.5, &all);
  for (const auto& cmd : all)
    for (int id = 1; id <= kRobotsPerTeam; ++id) EXPECT_TRUE(still(cmd[id - 1])) << id;
  for (int id = 1; id <= kRobotsPerTeam; ++id)
    EXPECT_EQ(agent.status(id).action, ActionKind::Stop) << id;
}

// A kick-off for the home team: each team positions in its own half (home y <= 0, away y >= 0),
// and the away team, the kicking team's opponents, outside the centre circle (2 m); the keepers
// stay in their goals.
TEST(TeamAgent, KickOffPositionsInTheOwnHalf) {
  const AgentParams p = params();
  TeamAgent home(Team::Home, p, kFieldMsl2024, 1);
  TeamAgent away(Team::Away, p, kFieldMsl2024, 1);
  Situation s;
  s.ball = {0.0, 0.0};
  const Situation turned =
      s.turned();  // the away team's robots where the home team's stand, turned
  for (TeamAgent* a : {&home, &away}) {
    play(*a, a == &home ? s : turned, 0.0, 0.2);
    a->on_refbox({RefboxCommandKind::Stop, std::nullopt, {}, 0.2});
    play(*a, a == &home ? s : turned, 0.2 + kStep, 0.5);
    a->on_refbox({RefboxCommandKind::Kickoff, Team::Home, {0.0, 0.0}, 0.7});
    play(*a, a == &home ? s : turned, 0.7 + kStep, 1.0);
  }
  for (int id = 1; id <= kRobotsPerTeam; ++id) {
    const RobotStatus h = home.status(id), a = away.status(id);
    // The keepers keep their goals; the field robots walk to their set-play places.
    const ActionKind expected = id == 1 ? ActionKind::KeeperCover : ActionKind::SetPlayPosition;
    EXPECT_EQ(h.action, expected) << id;
    EXPECT_EQ(a.action, expected) << id;
    EXPECT_LE(h.target.y, 1e-9) << id;
    EXPECT_GE(a.target.y, -1e-9) << id;
    EXPECT_GE(std::hypot(a.target.x, a.target.y), 2.0) << id;
  }
}

// The away team is the home team turned by pi: given the same situation turned, it commands the
// same robot-frame velocities and kicks tick by tick, and aims at the turned targets.
TEST(TeamAgent, TheAwayTeamIsTheHomeTeamTurned) {
  const AgentParams p = params();
  TeamAgent home(Team::Home, p, kFieldMsl2024, 7);
  TeamAgent away(Team::Away, p, kFieldMsl2024, 7);
  Situation s;
  std::vector<std::array<DriveCommand, kRobotsPerTeam>> h, a;
  play(home, s, 0.0, 1.0, &h);
  play(away, s.turned(), 0.0, 1.0, &a);
  ASSERT_EQ(h.size(), a.size());
  for (std::size_t k = 0; k < h.size(); ++k)
    for (int i = 0; i < kRobotsPerTeam; ++i) {
      EXPECT_NEAR(h[k][i].vx, a[k][i].vx, 1e-9) << k << " " << i;
      EXPECT_NEAR(h[k][i].vy, a[k][i].vy, 1e-9) << k << " " << i;
      EXPECT_NEAR(h[k][i].omega, a[k][i].omega, 1e-9) << k << " " << i;
      EXPECT_EQ(h[k][i].kick, a[k][i].kick) << k << " " << i;
    }
  for (int id = 1; id <= kRobotsPerTeam; ++id) {
    const RobotStatus hs = home.status(id), as = away.status(id);
    EXPECT_EQ(hs.role, as.role) << id;
    EXPECT_EQ(hs.action, as.action) << id;
    EXPECT_NEAR(as.target.x, -hs.target.x, 1e-9) << id;
    EXPECT_NEAR(as.target.y, -hs.target.y, 1e-9) << id;
  }
}

// A new set piece resets each part by its own rule (the team agent writes into none of them):
// the taker is chosen again with nothing sent, the corner play is inactive with its receiver's
// spot to be chosen again (and, at an own corner, a new decision from the CORNER's time), and
// no corner receiver must shoot; what the rule does not name is kept.
TEST(TeamAgentParts, ANewSetPieceResetsEachPart) {
  RestartTakerState taker;
  taker.id = 4;
  taker.kick.pending = true;
  taker.kick.t_sent = 3.0;
  taker.rankings.valid = true;
  taker.rankings.pass = 0.7;
  const RestartTakerState t2 = reset_on_set_piece(taker);
  EXPECT_EQ(t2.id, 0);
  EXPECT_FALSE(t2.kick.pending);
  EXPECT_EQ(t2.kick.t_sent, 0.0);
  EXPECT_FALSE(t2.rankings.valid);

  CornerPlay corner;
  corner.strategy = CornerStrategy::Push;
  corner.active = true;
  corner.t_given = 1.0;
  corner.decision.t = 2.0;
  corner.receiver.spot_set = true;
  corner.receiver.spot = V2(1.0, 8.0);
  const CornerPlay other_piece = reset_on_set_piece(corner, false, 5.0);
  EXPECT_FALSE(other_piece.active);
  EXPECT_FALSE(other_piece.receiver.spot_set);
  EXPECT_EQ(other_piece.strategy, CornerStrategy::Push);  // the benchmark's, for every corner
  EXPECT_EQ(other_piece.t_given, 1.0);
  EXPECT_TRUE(other_piece.decision.made());
  const CornerPlay own_corner = reset_on_set_piece(corner, true, 5.0);
  EXPECT_FALSE(own_corner.active);
  EXPECT_EQ(own_corner.t_given, 5.0);
  EXPECT_FALSE(own_corner.decision.made());
  EXPECT_EQ(own_corner.strategy, CornerStrategy::Push);

  AttackerMainState attacker;
  attacker.must_shoot = 3;
  attacker.cached_for = 2;
  const AttackerMainState a2 = reset_on_set_piece(attacker);
  EXPECT_EQ(a2.must_shoot, 0);
  EXPECT_EQ(a2.cached_for, 2);
}
