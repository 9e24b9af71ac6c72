// The KPI collector (matches/match/kpi.h) on scripted event sequences, each worked out by hand from
// the definitions in docs/tournament.md; and on a real match, the counts checked against the
// referee's own score and commands.
#include <cmath>

#include <gtest/gtest.h>

#include "matches/match/kpi.h"
#include "matches/match/match_loop.h"
#include "matches/config/team_file.h"

namespace mslsim {
namespace {

using agents::ActionKind;
using engine::EventKind;
using engine::TouchHow;

constexpr int kKeeper = 1;

// A scripted match: each step() is one step of the loop with the events given.
class Script {
 public:
  Script() : kpis_(kKeeper) {}
  Script& touch(Team team, int id, TouchHow how, ActionKind action = ActionKind::MoveTo) {
    engine::Event e;
    e.kind = EventKind::Touch;
    e.team = team;
    e.id = id;
    e.how = how;
    engine_.push_back(e);
    step_.actions[static_cast<std::size_t>((team == Team::Home ? 0 : kRobotsPerTeam) + id - 1)] =
        action;
    return *this;
  }
  Script& crossed(engine::Line line, double y) {
    engine::Event e;
    e.kind = EventKind::LineCrossed;
    e.line = line;
    e.y = y;
    engine_.push_back(e);
    return *this;
  }
  Script& goal_entered(double y) {
    engine::Event e;
    e.kind = EventKind::GoalEntered;
    e.y = y;
    engine_.push_back(e);
    return *this;
  }
  Script& goal(Team credited, Team scorer_team, int scorer, bool valid = true) {
    referee::RefereeEvent g;
    g.kind = referee::RefereeEventKind::Goal;
    g.team = credited;
    g.robot = referee::RobotRef{scorer_team, scorer};
    g.valid = valid;
    referee_.push_back(g);
    return *this;
  }
  Script& refbox(RefboxCommandKind kind, std::optional<Team> team = std::nullopt) {
    referee::RefereeEvent r;
    r.kind = referee::RefereeEventKind::Refbox;
    r.command.kind = kind;
    r.command.team = team;
    referee_.push_back(r);
    return *this;
  }
  Script& foul(Team team, int id) {
    referee::RefereeEvent f;
    f.kind = referee::RefereeEventKind::Foul;
    f.robot = referee::RobotRef{team, id};
    referee_.push_back(f);
    return *this;
  }
  Script& robot(Team team, int id, double x, double y, bool active = true) {
    engine::RobotState r;
    r.team = team;
    r.id = id;
    r.x = x;
    r.y = y;
    r.active = active;
    robots_.push_back(r);
    return *this;
  }
  // Ends the step at time t in `mode`.
  Script& step(double t, referee::PlayMode mode = referee::PlayMode::Play) {
    step_.t = t;
    step_.play_mode = mode;
    step_.engine_events = engine_;
    step_.referee_events = referee_;
    step_.robots = robots_;
    kpis_.on_step(step_);
    engine_.clear();
    referee_.clear();
    robots_.clear();
    step_ = KpiStep{};
    return *this;
  }
  const TeamKpis& home() const { return kpis_.kpis().home; }
  const TeamKpis& away() const { return kpis_.kpis().away; }

 private:
  KpiCollector kpis_;
  KpiStep step_;
  std::vector<engine::Event> engine_;
  std::vector<referee::RefereeEvent> referee_;
  std::vector<engine::RobotState> robots_;
};

TEST(Kpi, APassCapturedByATeamMateIsCompleted) {
  Script s;
  s.touch(Team::Home, 2, TouchHow::Kick, ActionKind::Pass).step(1.0);
  s.touch(Team::Home, 3, TouchHow::Capture, ActionKind::Receive).step(2.0);
  EXPECT_EQ(s.home().passes, 1);
  EXPECT_EQ(s.home().passes_completed, 1);
  EXPECT_EQ(s.home().shots, 0);
}

TEST(Kpi, APassTakenByAnOpponentOrBouncingOffATeamMateIsNot) {
  Script s;
  s.touch(Team::Home, 2, TouchHow::Kick, ActionKind::Pass).step(1.0);
  s.touch(Team::Away, 4, TouchHow::Capture, ActionKind::InterceptBall).step(2.0);
  s.touch(Team::Home, 2, TouchHow::Kick, ActionKind::LobPass).step(3.0);
  s.touch(Team::Home, 5, TouchHow::Bounce, ActionKind::MoveTo).step(4.0);  // no control
  s.touch(Team::Home, 5, TouchHow::Kick, ActionKind::Pass).step(5.0);
  s.crossed(engine::Line::Touch, 0.0).step(6.0);  // out before anyone
  EXPECT_EQ(s.home().passes, 3);
  EXPECT_EQ(s.home().passes_completed, 0);
}

TEST(Kpi, APassThePasserTouchesAgainWaitsForTheNextRobot) {
  Script s;
  s.touch(Team::Home, 2, TouchHow::Kick, ActionKind::Pass).step(1.0);
  s.touch(Team::Home, 2, TouchHow::Bounce, ActionKind::Pass).step(1.1);  // its own follow-through
  s.touch(Team::Home, 4, TouchHow::Capture, ActionKind::Receive).step(2.0);
  EXPECT_EQ(s.home().passes, 1);
  EXPECT_EQ(s.home().passes_completed, 1);
}

TEST(Kpi, APushPassPushedIntoTheGoalCountsThePassThePushTheShotAndTheGoal) {
  Script s;
  s.touch(Team::Home, 4, TouchHow::Kick, ActionKind::PassForPush).step(1.0);
  s.touch(Team::Home, 5, TouchHow::Push, ActionKind::PushDynamic).step(2.0);
  s.goal_entered(11.0).crossed(engine::Line::Goal, 11.0).goal(Team::Home, Team::Home, 5).step(2.5);
  const TeamKpis& h = s.home();
  EXPECT_EQ(h.passes, 1);
  EXPECT_EQ(h.passes_completed, 1);
  EXPECT_EQ(h.pushes, 1);
  EXPECT_EQ(h.shots, 1);
  EXPECT_EQ(h.shots_on_target, 1);
  EXPECT_EQ(h.pushes_scored, 1);
  EXPECT_EQ(h.goals, 1);
}

TEST(Kpi, ConsecutiveTouchesOfOnePusherAreOnePush) {
  Script s;
  s.touch(Team::Home, 5, TouchHow::Bounce, ActionKind::PushStatic).step(1.0);
  s.touch(Team::Home, 5, TouchHow::Bounce, ActionKind::PushStatic).step(1.01);
  s.touch(Team::Away, 3, TouchHow::Bounce).step(1.5);  // blocked
  s.touch(Team::Home, 5, TouchHow::Push, ActionKind::PushDynamic).step(2.0);
  EXPECT_EQ(s.home().pushes, 2);
  EXPECT_EQ(s.home().shots, 2);
  EXPECT_EQ(s.home().shots_on_target, 0);
}

TEST(Kpi, AShotSavedByTheKeeperIsOnTargetBlockedOrWideIsNot) {
  Script s;
  s.touch(Team::Away, 3, TouchHow::Kick, ActionKind::Shoot).step(1.0);
  s.touch(Team::Home, kKeeper, TouchHow::Capture, ActionKind::KeeperSave).step(1.5);  // saved
  s.touch(Team::Away, 3, TouchHow::Kick, ActionKind::Lob).step(2.0);
  s.touch(Team::Home, 2, TouchHow::Bounce, ActionKind::DefendBlock).step(2.5);  // blocked
  s.touch(Team::Away, 3, TouchHow::Kick, ActionKind::Shoot).step(3.0);
  s.crossed(engine::Line::Goal, -11.0).step(3.5);  // wide
  s.touch(Team::Away, 3, TouchHow::Kick, ActionKind::Shoot).step(4.0);
  s.refbox(RefboxCommandKind::Stop).step(4.1, referee::PlayMode::Stopped);  // play stopped
  s.goal_entered(-11.0).step(4.5,
                             referee::PlayMode::Stopped);  // after the stop: no longer that shot
  EXPECT_EQ(s.away().shots, 4);
  EXPECT_EQ(s.away().shots_on_target, 1);
  EXPECT_EQ(s.home().shots, 0);
}

TEST(Kpi, AGoalWinsOverTheLineCrossingOfItsStep) {
  Script s;
  s.touch(Team::Away, 3, TouchHow::Kick, ActionKind::Shoot).step(1.0);
  s.crossed(engine::Line::Goal, -11.0)
      .goal_entered(-11.0)
      .goal(Team::Away, Team::Away, 3)
      .step(1.5);
  EXPECT_EQ(s.away().shots_on_target, 1);
  EXPECT_EQ(s.away().goals, 1);
  EXPECT_EQ(s.away().pushes_scored, 0);  // a kick, not a push
}

TEST(Kpi, APushTheKeeperDeflectsInIsOnTargetButNotAPushScored) {
  Script s;
  s.touch(Team::Home, 5, TouchHow::Push, ActionKind::PushDynamic).step(1.0);
  s.touch(Team::Away, kKeeper, TouchHow::Bounce, ActionKind::KeeperSave).step(1.2);
  s.goal_entered(11.0).goal(Team::Home, Team::Away, kKeeper).step(1.4);
  EXPECT_EQ(s.home().shots_on_target, 1);
  EXPECT_EQ(s.home().goals, 1);
  EXPECT_EQ(s.home().pushes_scored, 0);
}

TEST(Kpi, AnInvalidGoalIsOnTargetButNoGoal) {
  Script s;
  s.touch(Team::Home, 5, TouchHow::Kick, ActionKind::Shoot).step(1.0);
  s.goal_entered(11.0).goal(Team::Home, Team::Home, 5, /*valid=*/false).step(1.4);
  EXPECT_EQ(s.home().shots_on_target, 1);
  EXPECT_EQ(s.home().goals, 0);
}

TEST(Kpi, PossessionIsPlayTimeSinceTheTeamsLastTouch) {
  // Steps every 0.5 s, each credited to the last toucher at its end. Home touches in the step
  // ending at 1.0, away in the one ending at 2.5, STOP in the one ending at 3.5 (stopped until
  // 4.5, then no one's ball until the next touch), home touches in the step ending at 5.0.
  // Home: the steps ending at 1.0, 1.5, 2.0 and 5.0, 5.5, 6.0 = 3 s; away: 2.5 and 3.0 = 1 s.
  Script s;
  for (double t = 0.0; t < 6.01; t += 0.5) {
    if (t == 1.0) s.touch(Team::Home, 2, TouchHow::Capture);
    if (t == 2.5) s.touch(Team::Away, 4, TouchHow::Capture);
    if (t == 3.5) s.refbox(RefboxCommandKind::Stop);
    if (t == 5.0) s.touch(Team::Home, 3, TouchHow::Bounce);
    const bool stopped = t >= 3.5 && t < 4.5;
    s.step(t, stopped ? referee::PlayMode::Stopped : referee::PlayMode::Play);
  }
  EXPECT_NEAR(s.home().possession_s, 3.0, 1e-12);
  EXPECT_NEAR(s.away().possession_s, 1.0, 1e-12);
  const nlohmann::json j = kpi_json(s.home(), s.away());
  EXPECT_NEAR(j["possession_share"].get<double>(), 0.75, 1e-12);
}

TEST(Kpi, SetPiecesByKindAndFoulsByTeam) {
  Script s;
  s.refbox(RefboxCommandKind::Kickoff, Team::Home).refbox(RefboxCommandKind::Start).step(0.0);
  s.refbox(RefboxCommandKind::Corner, Team::Away)
      .refbox(RefboxCommandKind::Corner, Team::Away)
      .step(1.0);
  s.refbox(RefboxCommandKind::Freekick, Team::Home)
      .refbox(RefboxCommandKind::Throwin, Team::Away)
      .step(2.0);
  s.refbox(RefboxCommandKind::Goalkick, Team::Home)
      .refbox(RefboxCommandKind::Penalty, Team::Away)
      .step(3.0);
  s.refbox(RefboxCommandKind::DropBall)
      .refbox(RefboxCommandKind::Goal, Team::Home)
      .step(4.0);  // no set piece of a team
  s.foul(Team::Away, 2).foul(Team::Away, 3).foul(Team::Home, 1).step(5.0);
  const nlohmann::json h = kpi_json(s.home(), s.away()), a = kpi_json(s.away(), s.home());
  EXPECT_EQ(h["set_pieces"], (nlohmann::json{{"kickoff", 1},
                                             {"free_kick", 1},
                                             {"goal_kick", 1},
                                             {"throw_in", 0},
                                             {"corner", 0},
                                             {"penalty", 0}}));
  EXPECT_EQ(a["set_pieces"], (nlohmann::json{{"kickoff", 0},
                                             {"free_kick", 0},
                                             {"goal_kick", 0},
                                             {"throw_in", 1},
                                             {"corner", 2},
                                             {"penalty", 1}}));
  EXPECT_EQ(h["fouls"], 1);
  EXPECT_EQ(a["fouls"], 2);
}

TEST(Kpi, DistanceIsThePathOfEveryActiveRobot) {
  Script s;
  s.robot(Team::Home, 1, 0, 0).robot(Team::Away, 2, 1, 1).step(0.0);
  s.robot(Team::Home, 1, 3, 4).robot(Team::Away, 2, 1, 1).step(0.1);         // home 5 m
  s.robot(Team::Home, 1, 3, 4).robot(Team::Away, 2, 1, 3).step(0.2);         // away 2 m
  s.robot(Team::Home, 1, 0, 0, false).robot(Team::Away, 2, 1, 3).step(0.3);  // taken off: no path
  s.robot(Team::Home, 1, 9, 9).robot(Team::Away, 2, 1, 3).step(0.4);         // back on: a new start
  s.robot(Team::Home, 1, 9, 10).robot(Team::Away, 2, 1, 3).step(0.5);        // home 1 m
  EXPECT_NEAR(s.home().distance_m, 6.0, 1e-12);
  EXPECT_NEAR(s.away().distance_m, 2.0, 1e-12);
}

TEST(Kpi, ARealMatchAgreesWithTheRefereesCounts) {
  // A short match through the real loop: the goals are the referee's score, the set pieces its
  // set-piece commands, every shot on target at most a shot, every completion at most a pass.
  Config config = Config::defaults();
  config.set_value("referee.half_duration", 60.0, "test");
  const TeamSpec home = load_team("thesis2013", config), away = load_team("push_averse", config);
  MatchLoop loop(MatchSpec{config, 3, 0, home, away});
  KpiCollector kpis(loop.referee().params().goalkeeper_id);
  int corners[2] = {0, 0}, kickoffs[2] = {0, 0}, fouls[2] = {0, 0};
  const auto count_referee = [&] {
    for (const auto& e : loop.referee_events()) {
      if (e.kind == referee::RefereeEventKind::Refbox && e.command.team) {
        const int t = *e.command.team == Team::Home ? 0 : 1;
        if (e.command.kind == RefboxCommandKind::Corner) ++corners[t];
        if (e.command.kind == RefboxCommandKind::Kickoff) ++kickoffs[t];
      }
      if (e.kind == referee::RefereeEventKind::Foul && e.robot)
        ++fouls[e.robot->team == Team::Home ? 0 : 1];
    }
  };
  loop.begin_match();
  count_referee();
  kpis.on_step(kpi_step(loop));
  while (loop.referee().play_mode() != referee::PlayMode::Ended) {
    loop.tick();
    count_referee();
    kpis.on_step(kpi_step(loop));
  }
  const auto& k = kpis.kpis();
  EXPECT_EQ(k.home.goals, loop.referee().score().home);
  EXPECT_EQ(k.away.goals, loop.referee().score().away);
  for (Team t : {Team::Home, Team::Away}) {
    const int i = t == Team::Home ? 0 : 1;
    const TeamKpis& x = k.of(t);
    EXPECT_EQ(x.set_pieces[static_cast<std::size_t>(SetPieceKind::Corner)], corners[i]);
    EXPECT_EQ(x.set_pieces[static_cast<std::size_t>(SetPieceKind::Kickoff)], kickoffs[i]);
    EXPECT_EQ(x.fouls, fouls[i]);
    EXPECT_LE(x.shots_on_target, x.shots);
    EXPECT_LE(x.passes_completed, x.passes);
    EXPECT_LE(x.pushes_scored, x.pushes);
    EXPECT_LE(x.pushes, x.shots);
    // Five robots at most 5 m/s for the match, and they do move.
    EXPECT_GT(x.distance_m, 10.0);
    EXPECT_LT(x.distance_m, 5 * 5.0 * loop.time());
  }
  EXPECT_GE(kickoffs[0] + kickoffs[1], 2);  // both halves
  EXPECT_LE(k.home.possession_s + k.away.possession_s, loop.time() + 1e-9);
  EXPECT_GT(k.home.possession_s + k.away.possession_s, 0.0);
}

}  // namespace
}  // namespace mslsim
