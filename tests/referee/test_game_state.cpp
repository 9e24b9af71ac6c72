// The referee's game state machine on hand-built truth (no engine): the set-piece sequence
// (STOP, command with the placed ball, positioning, START), ball in play, goals, outs, fouls,
// a stuck game, halves — each for both teams on both sides of the field (docs/design.md §3b).
#include <algorithm>
#include <functional>

#include "tests/referee/referee_test_util.h"

namespace mslsim::referee::test {
namespace {

using K = RefboxCommandKind;
using E = RefereeEventKind;

class Game : public testing::TestWithParam<Side> {
 protected:
  Side s = GetParam();
  RefereeParams params = [this] {
    RefereeParams p = rule_params();
    p.first_kickoff = s.t(Team::Home);
    return p;
  }();
  double dt = 0.05;
  double t = 0.0;
  Vec2 ball{0.0, 0.0};
  std::vector<engine::RobotState> rs = spread_robots(s);
  std::optional<Referee> ref;
  std::vector<RefereeEvent> log;  // every decision so far

  void make() { ref.emplace(params, kFieldMsl2024, kBallRadius); }
  engine::WorldState now() const { return state(t, ball, rs); }
  void record(std::span<const RefereeEvent> out) {
    for (const auto& e : out) {
      if (e.kind == E::Refbox && e.places_ball) ball = e.command.ball;
      log.push_back(e);
    }
  }
  std::vector<RefereeEvent> tick(std::vector<engine::Event> evs = {}) {
    t += dt;
    const auto out = ref->update(now(), evs);
    std::vector<RefereeEvent> copy(out.begin(), out.end());
    record(out);
    return copy;
  }
  // Ticks until `pred` holds after a tick (at most `limit` seconds); returns the tick's output.
  std::vector<RefereeEvent> tick_until(
      const std::function<bool(const std::vector<RefereeEvent>&)>& pred, double limit = 60.0) {
    const double end = t + limit;
    while (t < end) {
      auto out = tick();
      if (pred(out)) return out;
    }
    ADD_FAILURE() << "condition not reached within " << limit << " s";
    return {};
  }
  static bool has_command(const std::vector<RefereeEvent>& out, K k) {
    return std::any_of(out.begin(), out.end(), [k](const RefereeEvent& e) {
      return e.kind == E::Refbox && e.command.kind == k;
    });
  }
  const RefereeEvent* command_in(const std::vector<RefereeEvent>& out, K k) {
    for (const auto& e : out) {
      if (e.kind == E::Refbox && e.command.kind == k) return &e;
    }
    return nullptr;
  }
  engine::RobotState& home(int id) { return find(rs, s.t(Team::Home), id); }
  engine::RobotState& away(int id) { return find(rs, s.t(Team::Away), id); }
  void put(engine::RobotState& r, double x, double y) {
    const Vec2 q = s.p(x, y);
    r.x = q.x;
    r.y = q.y;
  }
  void move_ball(double x, double y) { ball = s.p(x, y); }
  Vec2 P(double x, double y) const { return s.p(x, y); }
  Team H() const { return s.t(Team::Home); }
  Team A() const { return s.t(Team::Away); }
  void expect_at(Vec2 got, Vec2 want) {
    EXPECT_NEAR(got.x, want.x, 1e-9);
    EXPECT_NEAR(got.y, want.y, 1e-9);
  }

  // A free kick for home at (1, 2) given and started, its taker home 4 beside the ball.
  void start_free_kick() {
    make();
    put(home(4), 1.0, 1.6);
    record(ref->begin_set_piece(now(), K::Freekick, H(), P(1.0, 2.0)));
    tick_until([](const auto& out) { return has_command(out, K::Start); });
  }
  // The free kick above, kicked by home 4 so that the ball is in play.
  void free_kick_in_play() {
    start_free_kick();
    tick({touch(t, H(), 4, P(1.0, 2.0))});
    move_ball(1.0, 2.6);
    const auto out = tick();
    ASSERT_EQ(of_kind(out, E::SetPieceTaken).size(), 1u);
  }
};

TEST_P(Game, MatchStartsWithFirstHalfAndKickoffThenStartOnceClear) {
  make();
  put(home(3), 0.0, -0.5);
  move_ball(2.0, 2.0);  // wherever the ball was: the kick-off places it on the centre mark
  const auto begin = ref->begin_match(now());
  ASSERT_EQ(commands(begin), (std::vector<K>{K::FirstHalf, K::Kickoff}));
  EXPECT_EQ(begin[1].command.team, H());
  EXPECT_TRUE(begin[1].places_ball);
  expect_at(begin[1].command.ball, {0.0, 0.0});
  EXPECT_EQ(begin[1].robots.size(), 10u);  // the log's snapshot of every robot
  EXPECT_EQ(begin[1].ball.x, 0.0);
  record(begin);
  EXPECT_EQ(ref->play_mode(), PlayMode::SetPiece);
  EXPECT_EQ(ref->taker_team(), H());
  EXPECT_EQ(ref->half(), 1);
  // Everyone is clear, but START comes only after the minimum positioning time (0.5 s).
  const auto out = tick_until([](const auto& o) { return has_command(o, K::Start); });
  EXPECT_NEAR(t, 0.5, 1e-9);
  EXPECT_EQ(ref->play_mode(), PlayMode::Play);
  EXPECT_EQ(ref->last_command().kind, K::Start);
  EXPECT_FALSE(ref->ball_in_play());
  EXPECT_FALSE(command_in(out, K::Start)->places_ball);
}

TEST_P(Game, StartWaitsForTheRobotsAndRecordsTooCloseAtTheEndOfPositioning) {
  make();
  put(home(4), 1.0, 1.6);
  put(away(2), 1.0, 3.0);  // 1 m from the ball: too close
  put(home(5), 0.0, 1.0);  // 1.41 m: a team-mate too close
  record(ref->begin_set_piece(now(), K::Freekick, H(), P(1.0, 2.0)));
  const auto out = tick_until([](const auto& o) { return has_command(o, K::Start); });
  EXPECT_NEAR(t, 10.0, 1e-9);
  const auto close = of_kind(out, E::TooClose);
  ASSERT_EQ(close.size(), 2u);
  for (const auto& c : close) {
    ASSERT_EQ(c.ids.size(), 1u);
    EXPECT_EQ(c.ids[0], c.team == H() ? 5 : 2);
  }
  // Had they kept their distances, START would have come after the minimum time.
  put(away(2), 1.0, 5.5);
  put(home(5), 0.0, -1.0);
  make();
  const double begin = t;
  record(ref->begin_set_piece(now(), K::Freekick, H(), P(1.0, 2.0)));
  const auto quick = tick_until([](const auto& o) { return has_command(o, K::Start); }, 2.0);
  EXPECT_NEAR(t - begin, 0.5, 1e-9);
  EXPECT_TRUE(of_kind(quick, E::TooClose).empty());
}

TEST_P(Game, StartWaitsUntilTheRobotsAreStillAndComesByTheTimeLimitIfTheyNeverAre) {
  make();
  put(home(4), 1.0, 1.6);
  record(ref->begin_set_piece(now(), K::Freekick, H(), P(1.0, 2.0)));
  // Far from the ball but still driving (0.5 m/s > 0.2 m/s): not placed yet.
  away(3).vx = 0.5;
  for (const double end = t + 1.0; t < end;) EXPECT_FALSE(has_command(tick(), K::Start));
  // Slow for 0.15 s, less than placed_hold (0.25 s), then driving again: it only passed
  // through a stop (as a robot does that turns round), no START.
  away(3).vx = 0.1;
  for (const double end = t + 0.15; t < end - 1e-9;) EXPECT_FALSE(has_command(tick(), K::Start));
  away(3).vx = 0.5;
  for (const double end = t + 0.5; t < end;) EXPECT_FALSE(has_command(tick(), K::Start));
  // Stopped for good: START once it has stood placed_hold, no too_close record.
  away(3).vx = 0.1;
  const double stopped = t;
  const auto out = tick_until([](const auto& o) { return has_command(o, K::Start); }, 1.0);
  // The next 0.05 s tick is the first that sees it standing; START placed_hold after that.
  EXPECT_NEAR(t - stopped, 0.05 + 0.25, 1e-9);
  EXPECT_TRUE(of_kind(out, E::TooClose).empty());
  // A robot that never stops: START by positioning_time (10 s) all the same.
  make();
  const double begin = t;
  record(ref->begin_set_piece(now(), K::Freekick, H(), P(1.0, 2.0)));
  home(2).vy = 1.0;
  tick_until([](const auto& o) { return has_command(o, K::Start); }, 12.0);
  EXPECT_NEAR(t - begin, 10.0, 1e-9);
}
TEST_P(Game, DistancesCountFromWhereTheBallIs) {
  make();
  put(home(4), 1.0, 1.6);
  put(away(2), 1.0, 5.05);  // 3.05 m from the spot
  record(ref->begin_set_piece(now(), K::Freekick, H(), P(1.0, 2.0)));
  move_ball(1.0, 2.08);  // nudged 0.08 m towards it (within the placement tolerance)
  const auto out = tick_until([](const auto& o) { return has_command(o, K::Start); });
  EXPECT_NEAR(t, 10.0, 1e-9);  // 2.97 m from the ball: too close until the time ran out
  const auto close = of_kind(out, E::TooClose);
  ASSERT_EQ(close.size(), 1u);
  EXPECT_EQ(close[0].team, A());
  EXPECT_FALSE(command_in(out, K::Start)->places_ball);
}

TEST_P(Game, BallInPlayAfterItMovedHalfAMetre) {
  start_free_kick();
  tick({touch(t, H(), 4, P(1.0, 2.0))});
  move_ball(1.0, 2.4);  // 0.4 m: not yet
  EXPECT_TRUE(of_kind(tick(), E::SetPieceTaken).empty());
  EXPECT_FALSE(ref->ball_in_play());
  EXPECT_TRUE(ref->set_piece().has_value());
  move_ball(1.0, 2.55);
  const auto taken = of_kind(tick(), E::SetPieceTaken);
  ASSERT_EQ(taken.size(), 1u);
  EXPECT_EQ(taken[0].team, H());
  EXPECT_EQ(taken[0].robot, (RobotRef{H(), 4}));
  EXPECT_FALSE(taken[0].by_timeout);
  EXPECT_TRUE(ref->ball_in_play());
  EXPECT_FALSE(ref->set_piece().has_value());
}

TEST_P(Game, InPlayCountsFromWhereTheBallLayAtStart) {
  make();
  put(home(4), 1.0, 1.6);
  record(ref->begin_set_piece(now(), K::Freekick, H(), P(1.0, 2.0)));
  move_ball(1.0, 2.08);  // nudged within the placement tolerance: not placed again
  const auto st = tick_until([](const auto& o) { return has_command(o, K::Start); });
  EXPECT_FALSE(command_in(st, K::Start)->places_ball);
  tick({touch(t, H(), 4, P(1.0, 2.08))});
  move_ball(1.0, 2.55);  // 0.55 m from the spot, 0.47 m from where it lay
  EXPECT_TRUE(of_kind(tick(), E::SetPieceTaken).empty());
  move_ball(1.0, 2.60);  // 0.52 m
  EXPECT_EQ(of_kind(tick(), E::SetPieceTaken).size(), 1u);
}

TEST_P(Game, BallInPlaySevenSecondsAfterStartWithoutAKick) {
  start_free_kick();
  const double start = t;
  const auto out = tick_until([](const auto& o) { return !of_kind(o, E::SetPieceTaken).empty(); });
  EXPECT_NEAR(t - start, 7.0, 1e-9);
  const auto taken = of_kind(out, E::SetPieceTaken);
  EXPECT_TRUE(taken[0].by_timeout);
  EXPECT_FALSE(taken[0].robot.has_value());
}

TEST_P(Game, TheKickerTouchingAgainFirstIsADoubleTouch) {
  free_kick_in_play();
  move_ball(1.0, 3.0);
  const auto out = tick({touch(t, H(), 4, P(1.0, 3.0))});
  const auto fouls = of_kind(out, E::Foul);
  ASSERT_EQ(fouls.size(), 1u);
  EXPECT_EQ(fouls[0].rule, FoulRule::DoubleTouch);
  EXPECT_EQ(fouls[0].robot, (RobotRef{H(), 4}));
  EXPECT_TRUE(has_command(out, K::Stop));
  EXPECT_EQ(ref->play_mode(), PlayMode::Stopped);
  // One second later: the free kick for the opponents where it happened.
  const auto fk = tick_until([](const auto& o) { return has_command(o, K::Freekick); });
  const auto* c = command_in(fk, K::Freekick);
  EXPECT_EQ(c->command.team, A());
  expect_at(c->command.ball, P(1.0, 3.0));
  EXPECT_TRUE(c->places_ball);
}

TEST_P(Game, NoDoubleTouchOnceAnotherRobotPlayedTheBall) {
  free_kick_in_play();
  tick({touch(t, H(), 5, P(1.0, 3.0))});
  const auto out = tick({touch(t, H(), 4, P(1.0, 3.5))});
  EXPECT_TRUE(of_kind(out, E::Foul).empty());
  EXPECT_EQ(ref->play_mode(), PlayMode::Play);
}

TEST_P(Game, AValidGoalScoresAndTheConcedingTeamKicksOff) {
  free_kick_in_play();
  put(home(2), 0.5, 7.0);
  move_ball(0.5, 7.3);
  tick({touch(t, H(), 2, P(0.5, 7.3))});
  move_ball(0.3, 11.05);
  const auto out =
      tick({line_crossed(t, engine::Line::Goal, P(0.3, 11.05)), goal_entered(t, P(0.3, 11.05))});
  const auto goals = of_kind(out, E::Goal);
  ASSERT_EQ(goals.size(), 1u);
  EXPECT_TRUE(goals[0].valid);
  EXPECT_EQ(goals[0].team, H());
  EXPECT_EQ(goals[0].robot, (RobotRef{H(), 2}));
  EXPECT_TRUE(of_kind(out, E::Out).empty());  // a goal, not an out
  EXPECT_EQ(commands(out), (std::vector<K>{K::Stop, K::Goal}));
  EXPECT_EQ(ref->last_command().kind, K::Goal);
  EXPECT_EQ(ref->last_command().team, H());
  EXPECT_EQ(ref->score().of(H()), 1);
  EXPECT_EQ(ref->score().of(A()), 0);
  const auto ko = tick_until([](const auto& o) { return has_command(o, K::Kickoff); });
  const auto* c = command_in(ko, K::Kickoff);
  EXPECT_EQ(c->command.team, A());
  expect_at(c->command.ball, {0.0, 0.0});
}

TEST_P(Game, AnInvalidGoalIsLoggedAndRestartsWithAGoalKick) {
  free_kick_in_play();  // home 4 took it and shoots straight in: indirect
  move_ball(0.3, 11.05);
  const auto out = tick({goal_entered(t, P(0.3, 11.05))});
  const auto goals = of_kind(out, E::Goal);
  ASSERT_EQ(goals.size(), 1u);
  EXPECT_FALSE(goals[0].valid);
  EXPECT_EQ(goals[0].reason, GoalInvalidReason::Indirect);
  EXPECT_EQ(ref->score(), Score{});
  const auto gk = tick_until([](const auto& o) { return has_command(o, K::Goalkick); });
  const auto* c = command_in(gk, K::Goalkick);
  EXPECT_EQ(c->command.team, A());
  expect_at(c->command.ball, P(3.5, 7.4));
}

TEST_P(Game, APenaltyMayScoreDirectly) {
  make();
  put(home(4), 0.0, 7.0);
  put(away(1), 0.0, 10.6);  // the keeper in its goal area
  put(away(3), 0.0, 4.0);
  record(ref->begin_set_piece(now(), K::Penalty, H(), P(0.0, 7.4)));
  const auto st = tick_until([](const auto& o) { return has_command(o, K::Start); }, 2.0);
  EXPECT_TRUE(of_kind(st, E::TooClose).empty());
  tick({touch(t, H(), 4, P(0.0, 7.4))});
  move_ball(0.0, 8.0);
  ASSERT_EQ(of_kind(tick(), E::SetPieceTaken).size(), 1u);
  move_ball(0.2, 11.05);
  const auto goals = of_kind(tick({goal_entered(t, P(0.2, 11.05))}), E::Goal);
  ASSERT_EQ(goals.size(), 1u);
  EXPECT_TRUE(goals[0].valid);
  EXPECT_EQ(ref->score().of(H()), 1);
}

TEST_P(Game, OutOverTheTouchLineIsAThrowInForTheOpponents) {
  free_kick_in_play();
  tick({touch(t, A(), 3, P(6.5, 1.0))});
  move_ball(7.12, 1.2);
  const auto out = tick({line_crossed(t, engine::Line::Touch, P(7.12, 1.2))});
  const auto outs = of_kind(out, E::Out);
  ASSERT_EQ(outs.size(), 1u);
  EXPECT_EQ(outs[0].line, engine::Line::Touch);
  EXPECT_EQ(outs[0].robot, (RobotRef{A(), 3}));
  const auto ti = tick_until([](const auto& o) { return has_command(o, K::Throwin); });
  const auto* c = command_in(ti, K::Throwin);
  EXPECT_EQ(c->command.team, H());
  expect_at(c->command.ball, P(7.0, 1.2));
}

TEST_P(Game, OutOverTheGoalLineByADefenderIsACorner) {
  free_kick_in_play();
  tick({touch(t, A(), 1, P(-2.0, 10.8))});
  move_ball(-2.5, 11.12);
  tick({line_crossed(t, engine::Line::Goal, P(-2.5, 11.12))});
  const auto c = tick_until([](const auto& o) { return has_command(o, K::Corner); });
  EXPECT_EQ(command_in(c, K::Corner)->command.team, H());
  expect_at(command_in(c, K::Corner)->command.ball, P(-6.75, 10.75));
}

TEST_P(Game, DribblingMoreThanThreeMetresIsAFoul) {
  free_kick_in_play();
  auto& r = home(2);
  put(r, 0.0, 3.0);
  r.vy = s.vx(1.0);
  r.theta = s.heading(1.5707963267948966);
  r.has_ball = true;
  move_ball(0.0, 3.35);
  tick({touch(t, H(), 2, P(0.0, 3.35), engine::TouchHow::Capture)});
  for (double y = 3.35; y < 6.3; y += 0.1) {
    put(r, 0.0, y - 0.35);
    move_ball(0.0, y);
    ASSERT_TRUE(of_kind(tick(), E::Foul).empty()) << y;
  }
  put(r, 0.0, 6.0);
  move_ball(0.0, 6.4);  // 3.05 m from the catch point
  const auto fouls = of_kind(tick(), E::Foul);
  ASSERT_EQ(fouls.size(), 1u);
  EXPECT_EQ(fouls[0].rule, FoulRule::DribbleDistance);
  EXPECT_EQ(fouls[0].robot, (RobotRef{H(), 2}));
  const auto fk = tick_until([](const auto& o) { return has_command(o, K::Freekick); });
  EXPECT_EQ(command_in(fk, K::Freekick)->command.team, A());
  expect_at(command_in(fk, K::Freekick)->command.ball, P(0.0, 6.4));
}

TEST_P(Game, HoldingTheBallStillForMoreThanASecondIsAFoul) {
  free_kick_in_play();
  auto& r = home(2);
  put(r, 0.0, 3.0);
  r.theta = s.heading(1.5707963267948966);
  r.has_ball = true;
  move_ball(0.0, 3.35);
  const double caught = t + dt;
  auto out = tick({touch(t + dt, H(), 2, P(0.0, 3.35), engine::TouchHow::Capture)});
  while (t - caught < 0.95) {
    ASSERT_TRUE(of_kind(out, E::Foul).empty()) << t - caught;
    out = tick();
  }
  out = tick_until([](const auto& o) { return !of_kind(o, E::Foul).empty(); }, 0.2);
  EXPECT_GT(t - caught, 1.0);
  EXPECT_EQ(of_kind(out, E::Foul)[0].rule, FoulRule::HoldingStill);
}

TEST_P(Game, TheBallDeepInTheHullIsAFoul) {
  free_kick_in_play();
  auto& r = home(2);
  put(r, 0.0, 3.0);
  r.theta = s.heading(1.5707963267948966);
  r.vy = s.vx(1.0);
  r.has_ball = true;
  move_ball(0.0, 3.0 + 0.258 + kBallRadius - 0.06);  // 0.06 m < 0.0733: legal
  EXPECT_TRUE(of_kind(tick(), E::Foul).empty());
  move_ball(0.0, 3.0 + 0.258 + kBallRadius - 0.09);  // 0.09 m > 1/3 of 0.22 m
  const auto fouls = of_kind(tick(), E::Foul);
  ASSERT_EQ(fouls.size(), 1u);
  EXPECT_EQ(fouls[0].rule, FoulRule::BallInHull);
}

TEST_P(Game, ASecondFieldRobotInTheOwnPenaltyAreaIsAFoul) {
  free_kick_in_play();
  // The keeper and one field robot: allowed however long.
  put(home(1), 0.0, -10.5);
  put(home(2), 2.0, -9.5);
  for (int i = 0; i < 60; ++i) ASSERT_TRUE(of_kind(tick(), E::Foul).empty());
  // A second field robot comes in: a foul after more than 1 s; it is the offender.
  put(home(3), -2.0, -9.0);
  const double entered = t + dt;
  const auto out = tick_until([](const auto& o) { return !of_kind(o, E::Foul).empty(); }, 2.0);
  EXPECT_GT(t - entered, 1.0);
  const auto f = of_kind(out, E::Foul)[0];
  EXPECT_EQ(f.rule, FoulRule::PenaltyAreaCrowded);
  EXPECT_EQ(f.robot, (RobotRef{H(), 3}));
  const auto fk = tick_until([](const auto& o) { return has_command(o, K::Freekick); });
  EXPECT_EQ(command_in(fk, K::Freekick)->command.team, A());
  expect_at(command_in(fk, K::Freekick)->command.ball, P(-3.5, -7.4));
}

TEST_P(Game, ARobotInTheOpponentsGoalAreaIsAFoul) {
  free_kick_in_play();
  put(home(5), 0.5, 10.6);
  const auto out = tick_until([](const auto& o) { return !of_kind(o, E::Foul).empty(); }, 2.0);
  const auto f = of_kind(out, E::Foul)[0];
  EXPECT_EQ(f.rule, FoulRule::GoalAreaIntrusion);
  EXPECT_EQ(f.robot, (RobotRef{H(), 5}));
  const auto fk = tick_until([](const auto& o) { return has_command(o, K::Freekick); });
  EXPECT_EQ(command_in(fk, K::Freekick)->command.team, A());
  expect_at(command_in(fk, K::Freekick)->command.ball, P(3.5, 7.4));
}

TEST_P(Game, ChargingInTheOwnPenaltyAreaGivesAPenalty) {
  free_kick_in_play();
  put(home(2), 1.0, -9.5);
  home(2).vx = s.vx(2.5);
  put(away(3), 1.5, -9.5);
  const auto out = tick({contact(t, H(), 2, A(), 3, 2.5)});
  const auto fouls = of_kind(out, E::Foul);
  ASSERT_EQ(fouls.size(), 1u);
  EXPECT_EQ(fouls[0].rule, FoulRule::Charging);
  EXPECT_EQ(fouls[0].robot, (RobotRef{H(), 2}));
  const auto pk = tick_until([](const auto& o) { return has_command(o, K::Penalty); });
  EXPECT_EQ(command_in(pk, K::Penalty)->command.team, A());
  expect_at(command_in(pk, K::Penalty)->command.ball, P(0.0, -7.4));
}

TEST_P(Game, AStuckGameEndsInADroppedBall) {
  free_kick_in_play();
  move_ball(2.0, 2.8);  // rests here, within 0.5 m of where it was
  const double since = t;
  const auto out = tick_until([](const auto& o) { return has_command(o, K::Stop); }, 12.0);
  EXPECT_GT(t - since, 10.0);
  EXPECT_LT(t - since, 10.2);
  const auto db = tick_until([](const auto& o) { return has_command(o, K::DropBall); });
  EXPECT_FALSE(command_in(db, K::DropBall)->command.team.has_value());
  expect_at(command_in(db, K::DropBall)->command.ball, P(2.0, 2.8));
  // Everyone 1 m away: START, and a dropped ball is in play at once.
  const auto st = tick_until([](const auto& o) { return has_command(o, K::Start); });
  EXPECT_EQ(of_kind(st, E::SetPieceTaken).size(), 1u);
  EXPECT_TRUE(ref->ball_in_play());
  (void)out;
}

TEST_P(Game, ABallMovedDuringPositioningIsPlacedAgainWithStart) {
  make();
  put(home(4), 1.0, 1.6);
  record(ref->begin_set_piece(now(), K::Corner, H(), P(6.75, 10.75)));
  move_ball(6.0, 10.0);  // knocked away before START
  // Nothing a robot does before START counts: no goal, no out.
  tick({goal_entered(t, P(0.0, 11.05))});
  const auto st = tick_until([](const auto& o) { return has_command(o, K::Start); });
  const auto* c = command_in(st, K::Start);
  EXPECT_TRUE(c->places_ball);
  expect_at(c->command.ball, P(6.75, 10.75));
  EXPECT_EQ(ref->score(), Score{});
  EXPECT_TRUE(of_kind(log, E::Goal).empty());
}

TEST_P(Game, HalvesHalfTimeAndTheEndOfTheGame) {
  params.half_duration = 20.0;
  make();
  put(home(3), 0.0, -0.5);
  record(ref->begin_match(now()));
  auto out = tick_until([](const auto& o) { return has_command(o, K::HalfTime); }, 25.0);
  EXPECT_NEAR(t, 20.0, 1e-9);
  EXPECT_EQ(commands(out).front(), K::Stop);
  EXPECT_EQ(ref->play_mode(), PlayMode::HalfTime);
  out = tick_until([](const auto& o) { return has_command(o, K::SecondHalf); }, 5.0);
  EXPECT_NEAR(t, 22.0, 1e-9);
  EXPECT_EQ(ref->half(), 2);
  // The second half is kicked off by the other team.
  ASSERT_NE(command_in(out, K::Kickoff), nullptr);
  EXPECT_EQ(command_in(out, K::Kickoff)->command.team, A());
  out = tick_until([](const auto& o) { return has_command(o, K::EndGame); }, 25.0);
  EXPECT_NEAR(t, 42.0, 1e-9);
  EXPECT_EQ(ref->play_mode(), PlayMode::Ended);
  EXPECT_TRUE(tick().empty());  // nothing after the end
}

INSTANTIATE_TEST_SUITE_P(BothSides, Game, testing::Values(Side{false}, Side{true}), side_name);

TEST(Referee, RejectsUnusableParametersAndRequests) {
  RefereeParams p = rule_params();
  p.goalkeeper_id = 0;
  EXPECT_THROW(Referee(p, kFieldMsl2024, kBallRadius), std::invalid_argument);
  p = rule_params();
  p.positioning_time = 0.1;  // below the minimum
  EXPECT_THROW(Referee(p, kFieldMsl2024, kBallRadius), std::invalid_argument);
  Referee ref(rule_params(), kFieldMsl2024, kBallRadius);
  const auto st = state(0.0, {}, spread_robots(Side{}));
  EXPECT_THROW(ref.begin_set_piece(st, K::Start, Team::Home, {}), std::invalid_argument);
  EXPECT_THROW(ref.begin_set_piece(st, K::Corner, std::nullopt, {}), std::invalid_argument);
  EXPECT_THROW(ref.begin_set_piece(st, K::Corner, Team::Home, {8.0, 0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace mslsim::referee::test
