// The restart taker (agents/restart_taker.h): who takes, the skill selector's decision between
// push and pass (the weighted rankings and the hysteresis; a restart is always taken), and the
// taker's steps from its wait to its confirmed kick, a corner's decided play included.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "agents/ball_actions.h"
#include "agents/restart_taker.h"
#include "team_fixture.h"
#include "test_random.h"

using namespace mslsim;
using namespace mslsim::agents;

namespace {

RestartRanks rankings(double push, double pass, double push_soft = 0.0, double pass_soft = 0.0) {
  return {push, pass, push_soft, pass_soft, 0};
}

// An own set piece of `kind` restarted (START given at `t_start`) with the ball at `ball`, taken
// by robot 4.
void restart(test::TeamFixture& t, RefboxCommandKind kind, const V2& ball, double t_start) {
  t.game.phase = Phase::Restart;
  t.game.set_piece.kind = kind;
  t.game.set_piece.ours = true;
  t.game.set_piece.ball = ball;
  t.game.live_ball = ball;
  t.game.t_start = t_start;
  t.ball(ball);
}

// An own corner from (6.75, 10.75) after START at 10 s: robot 4 behind the ball takes it, the
// attacker assist 3 waits at its corner spot (1, 8).
void own_corner_taken_by_4(test::TeamFixture& t) {
  const V2 ball(6.75, 10.75);
  restart(t, RefboxCommandKind::Corner, ball, 10.0);
  t.place(3, V2(1.0, 8.0), 0.0);
  t.place(4, ball + V2(0.3, 0.3), -2.5);
  t.set_pose[2].pos = V2(1.0, 8.0);
}

}  // namespace

// The active field robot nearest the placed ball takes it; never the goalkeeper.
TEST(RestartTaker, TheNearestFieldRobotTakes) {
  test::TeamFixture t;
  for (int id = 2; id <= 5; ++id) t.place(id, V2(id, 0.0), 0.0);
  EXPECT_EQ(choose_taker(V2(4.2, 0.5), t.scenes, t.active, 1), 4);
  t.active[3] = false;
  EXPECT_EQ(choose_taker(V2(4.2, 0.5), t.scenes, t.active, 1), 5);
  // The keeper at the ball does not take it.
  EXPECT_EQ(choose_taker(V2(0.0, -10.4), t.scenes, t.active, 1), 2);
  std::array<bool, kRobotsPerTeam> none{};
  EXPECT_EQ(choose_taker(V2(0, 0), t.scenes, none, 1), 0);
}

// The skill selector takes the better weighted ranking, keeping the current skill within the
// hysteresis (0.1); the weights steer it.
TEST(RestartTaker, TheSelectorTakesTheBetterWeightedRanking) {
  SkillSelectorParams equal;
  equal.weights.fill(1.0);  // the rankings alone decide (the default team weighs the push 0.5)
  const SkillSelector plain{equal};
  EXPECT_TRUE(restart_push_or_pass(rankings(0.6, 0.3), plain, SetPlayParams{}).push);
  EXPECT_FALSE(restart_push_or_pass(rankings(0.3, 0.6), plain, SetPlayParams{}).push);
  SkillSelectorParams averse;
  averse.weights[static_cast<int>(Skill::Push)] = 0.4;
  EXPECT_FALSE(
      restart_push_or_pass(rankings(0.6, 0.3), SkillSelector{averse}, SetPlayParams{}).push);
  // Hysteresis: having chosen the pass, a push better by less than 0.1 does not take over.
  SkillSelector chose_pass{equal};
  chose_pass.force(Skill::Pass);
  EXPECT_FALSE(restart_push_or_pass(rankings(0.55, 0.5), chose_pass, SetPlayParams{}).push);
  EXPECT_TRUE(restart_push_or_pass(rankings(0.65, 0.5), chose_pass, SetPlayParams{}).push);
  const RestartKickChoice c = restart_push_or_pass(rankings(0.6, 0.3), plain, SetPlayParams{});
  ASSERT_TRUE(c.selected && c.choice);
  EXPECT_EQ(c.choice->skill, Skill::Push);
  EXPECT_DOUBLE_EQ(c.choice->rankings[static_cast<int>(Skill::Push)], 0.6);
}

// A restart must be taken: when neither ranks, their soft values decide; with no soft values
// either, the pass (always possible) is taken.
TEST(RestartTaker, ARestartIsAlwaysTaken) {
  const SkillSelector sel{SkillSelectorParams{}};
  EXPECT_TRUE(restart_push_or_pass(rankings(0.0, 0.0, 0.7, 0.2), sel, SetPlayParams{}).push);
  EXPECT_FALSE(restart_push_or_pass(rankings(0.0, 0.0, 0.2, 0.7), sel, SetPlayParams{}).push);
  const RestartKickChoice floor = restart_push_or_pass(rankings(0.0, 0.0), sel, SetPlayParams{});
  ASSERT_TRUE(floor.choice);
  EXPECT_EQ(floor.choice->skill, Skill::Pass);
  // Property: any real ranking beats any soft one (they are scaled far below).
  test::Noise n(3);
  for (int k = 0; k < 200; ++k) {
    const double real = n.uniform(0.01, 1.0);
    EXPECT_TRUE(
        restart_push_or_pass(rankings(real, 0.0, 0.0, n.uniform(0, 1)), sel, SetPlayParams{}).push);
  }
}

// After START the taker waits agents.set_play.taker_wait at its pose behind the ball (going round
// the ball), then shoots a penalty: lined up and aimed, it kicks and the kick is pending.
TEST(RestartTaker, TheTakerWaitsThenShootsAPenalty) {
  test::TeamFixture t;
  const V2 ball(0.0, t.f.half_length() - t.f.penalty_mark);
  restart(t, RefboxCommandKind::Penalty, ball, 10.0);
  const double mouth = t.p.robot.front_offset + t.p.robot.ball_radius;
  t.place(4, ball - V2(0.0, mouth), 0.5 * std::numbers::pi);
  TeamPlan plan;
  RestartTakerState taker;
  taker.id = 4;
  const SkillSelector sel{SkillSelectorParams{}};
  TakerStep st = taker_step(t.view, {10.2, plan, taker, false, CornerStrategy::Auto,
                                     CornerDecision{}, sel, false, nullptr});
  EXPECT_EQ(st.intent.action, ActionKind::SetPlayPosition);
  EXPECT_FALSE(st.intent.goal.kick);
  EXPECT_FALSE(st.intent.goal.handler_on);
  st = taker_step(t.view, {10.6, plan, taker, false, CornerStrategy::Auto, CornerDecision{}, sel,
                           false, nullptr});
  EXPECT_EQ(st.intent.action, ActionKind::Shoot);
  EXPECT_TRUE(st.intent.goal.kick);
  EXPECT_TRUE(st.taker.kick.pending);
  EXPECT_DOUBLE_EQ(st.taker.kick.t_sent, 10.6);
  EXPECT_FALSE(st.decision);  // a penalty is direct: no push-or-pass decision
}

// The commanded kick is repeated standing still until it is seen leaving (then confirmed, the
// taker backs off) or agents.kick.confirm_time has passed (then the taker approaches again).
TEST(RestartTaker, APendingKickIsConfirmedOrTriedAgain) {
  test::TeamFixture t;
  const V2 ball(6.5, 10.5);
  restart(t, RefboxCommandKind::Freekick, ball, 10.0);
  t.place(4, ball - V2(0.4, 0.0), 0.0);
  MotionGoal commanded;
  commanded.kick = true;
  commanded.kick_speed = 6.0;
  RestartTakerState taker;
  taker.id = 4;
  taker.kick = send_restart_kick(RestartKick{}, 11.0, commanded, 0.0);
  const TeamPlan plan;
  const SkillSelector sel{SkillSelectorParams{}};
  TakerStep st = taker_step(t.view, {11.1, plan, taker, false, CornerStrategy::Auto,
                                     CornerDecision{}, sel, false, nullptr});
  EXPECT_TRUE(st.intent.goal.kick);
  EXPECT_EQ(st.intent.goal.target, t.scene(4).self.pos);
  EXPECT_FALSE(st.confirmed);
  // Seen leaving: confirmed with the command's time and speed; the taker backs off.
  t.ball(ball + V2(0.3, 0.0), V2(5.0, 0.0));
  st = taker_step(t.view, {11.2, plan, taker, false, CornerStrategy::Auto, CornerDecision{}, sel,
                           false, nullptr});
  ASSERT_TRUE(st.confirmed);
  EXPECT_DOUBLE_EQ(st.confirmed->t, 11.0);
  EXPECT_DOUBLE_EQ(st.confirmed->speed, 6.0);
  EXPECT_TRUE(st.taker.kick.kicked);
  EXPECT_FALSE(st.intent.goal.kick);
  EXPECT_FALSE(st.intent.goal.handler_on);
  // Not seen within the confirm time: tried again.
  t.ball(ball);
  st = taker_step(t.view, {11.0 + t.p.kick.confirm_time + 0.01, plan, taker, false,
                           CornerStrategy::Auto, CornerDecision{}, sel, false, nullptr});
  EXPECT_FALSE(st.taker.kick.pending);
  EXPECT_FALSE(st.confirmed);
}

// At an own corner with a forced push the taker plans the push to the attacker assist, aims at
// its POI, and reports the corner play's decision.
TEST(RestartTaker, AForcedCornerPushPlansThePushToTheAssist) {
  test::TeamFixture t;
  own_corner_taken_by_4(t);
  RestartTakerState taker;
  taker.id = 4;
  const SkillSelector sel{SkillSelectorParams{}};
  const TakerStep st = taker_step(t.view, {11.0, TeamPlan{}, taker, true, CornerStrategy::Push,
                                           CornerDecision{}, sel, false, nullptr});
  ASSERT_TRUE(st.decision);
  EXPECT_TRUE(st.decision->push);
  EXPECT_TRUE(st.corner);
  // Decided here, at the taker's first ranking: the corner play is pinned to the push.
  ASSERT_TRUE(st.corner_decision);
  EXPECT_EQ(st.corner_decision->chosen, Skill::Push);
  EXPECT_FALSE(st.corner_decision->at_setup);
  EXPECT_DOUBLE_EQ(st.corner_decision->t, 11.0);
  EXPECT_EQ(st.intent.action, ActionKind::PassForPush);
  EXPECT_EQ(st.plan.kind, TeamPlan::Kind::Push);
  EXPECT_EQ(st.plan.receiver, 3);
  EXPECT_TRUE(st.plan.push.forced);
  EXPECT_EQ(st.plan.push.spot, V2(1.0, 8.0));  // the anchor: the receiver's corner spot
  EXPECT_TRUE(st.taker.rankings.valid);
  EXPECT_EQ(st.taker.rankings.mate, 3);
  // Handle: a pass to the same team-mate instead.
  const TakerStep pass = taker_step(t.view, {11.0, TeamPlan{}, taker, true, CornerStrategy::Handle,
                                             CornerDecision{}, sel, false, nullptr});
  EXPECT_EQ(pass.intent.action, ActionKind::Pass);
  EXPECT_EQ(pass.plan.kind, TeamPlan::Kind::Receive);
  EXPECT_FALSE(pass.decision->push);
  // Both made the selector's free choice on the same rankings.
  ASSERT_TRUE(pass.corner_decision);
  EXPECT_EQ(pass.corner_decision->free_choice, st.corner_decision->free_choice);
}

// Once the corner play is decided the taker plays it whatever the strategy says and whatever
// ranks now: a pass decision under the push strategy is a pass, a push decision under handle a
// push (committed: the plan is the forced one), and no decision is made again.
TEST(RestartTaker, ADecidedCornerPlayIsPlayedWhateverRanksNow) {
  test::TeamFixture t;
  own_corner_taken_by_4(t);
  RestartTakerState taker;
  taker.id = 4;
  const SkillSelector sel{SkillSelectorParams{}};
  CornerDecision pass;
  pass.t = 9.5;
  pass.chosen = Skill::Pass;
  const TakerStep a = taker_step(
      t.view, {11.0, TeamPlan{}, taker, true, CornerStrategy::Push, pass, sel, false, nullptr});
  EXPECT_EQ(a.plan.kind, TeamPlan::Kind::Receive);
  EXPECT_FALSE(a.corner_decision);
  EXPECT_FALSE(a.intent.selected);
  CornerDecision push = pass;
  push.chosen = Skill::Push;
  const TakerStep b = taker_step(
      t.view, {11.0, TeamPlan{}, taker, true, CornerStrategy::Handle, push, sel, false, nullptr});
  EXPECT_EQ(b.plan.kind, TeamPlan::Kind::Push);
  EXPECT_TRUE(b.plan.push.forced);
  EXPECT_FALSE(b.corner_decision);
}
