// The team agent's parts as parts (agents/part.h): each owns its state, resets itself on the
// phase change its rule names and on no other, moves from running to passed on a worked case,
// and names in its diagnostics what it decided. Worked cases on the 2024 field with the default
// parameters (tests/agents/team_fixture.h).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "agents/attacker_main.h"
#include "agents/ball_actions.h"
#include "agents/corner_play.h"
#include "agents/restart_taker.h"
#include "agents/role_behaviours.h"
#include "team_fixture.h"

using namespace mslsim;
using namespace mslsim::agents;

namespace {

constexpr PhaseChange kAllChanges[] = {PhaseChange::Stopped, PhaseChange::Halted,
                                       PhaseChange::Started, PhaseChange::Resumed,
                                       PhaseChange::SetPieceGiven};

// An own set piece of `kind` with the ball at `ball` in `phase` (START at `t_start`).
void own_set_piece(test::TeamFixture& t, RefboxCommandKind kind, const V2& ball, Phase phase,
                   double t_start = 0.0) {
  t.game.phase = phase;
  t.game.set_piece.kind = kind;
  t.game.set_piece.ours = true;
  t.game.set_piece.ball = ball;
  t.game.live_ball = ball;
  t.game.t_start = t_start;
  t.ball(ball);
}

// A penalty restarted at 10 s, robot 4 at the mouth's distance behind the ball facing the goal.
void penalty_by_4(test::TeamFixture& t) {
  const V2 ball(0.0, t.f.half_length() - t.f.penalty_mark);
  own_set_piece(t, RefboxCommandKind::Penalty, ball, Phase::Positioning);
  const double mouth = t.p.robot.front_offset + t.p.robot.ball_radius;
  t.place(4, ball - V2(0.0, mouth), 0.5 * std::numbers::pi);
  for (int id : {2, 3, 5}) t.place(id, V2(-3.0 + id, 0.0), 0.0);
}

RestartTaker::Inputs taker_inputs(double t, const TeamPlan& plan, const SkillSelector& sel,
                                  CornerStrategy strategy = CornerStrategy::Auto) {
  static const CornerDecision kNone;
  return {t, plan, true, strategy, kNone, sel, false, nullptr};
}

}  // namespace

// ---- the restart taker --------------------------------------------------------------------------

// Chosen once while an own set piece is positioned (the field robot nearest the ball, 4 here), kept
// whatever other phase change comes, forgotten on a new set piece only.
TEST(RestartTakerPart, ChoosesWhilePositioningAndResetsOnANewSetPieceOnly) {
  test::TeamFixture t;
  penalty_by_4(t);
  RestartTaker taker(t.p.set_play);
  EXPECT_EQ(taker.id(), 0);
  taker.choose(t.view);
  EXPECT_EQ(taker.id(), 4);
  t.place(5, t.game.set_piece.ball + V2(0.1, 0.0), 0.0);  // nearer now: the choice is kept
  taker.choose(t.view);
  EXPECT_EQ(taker.id(), 4);
  for (PhaseChange c : kAllChanges) {
    if (c == PhaseChange::SetPieceGiven) continue;
    taker.reset({c, t.game, 1.0});
    EXPECT_EQ(taker.id(), 4) << static_cast<int>(c);
  }
  taker.reset({PhaseChange::SetPieceGiven, t.game, 2.0});
  EXPECT_EQ(taker.id(), 0);
  EXPECT_FALSE(taker.state().kick.pending);
  EXPECT_FALSE(taker.state().rankings.valid);
  // Not while playing, nor for the opponents' set piece.
  t.game.phase = Phase::Play;
  taker.choose(t.view);
  EXPECT_EQ(taker.id(), 0);
  t.game.phase = Phase::Positioning;
  t.game.set_piece.ours = false;
  taker.choose(t.view);
  EXPECT_EQ(taker.id(), 0);
}

// A penalty: running while it waits agents.set_play.taker_wait (0.5 s) and while its shot is
// pending, passed when the ball is seen leaving; the kick it reports is the one commanded.
TEST(RestartTakerPart, RunningUntilItsKickIsSeenLeavingThenPassed) {
  test::TeamFixture t;
  penalty_by_4(t);
  RestartTaker taker(t.p.set_play);
  taker.choose(t.view);
  t.game.phase = Phase::Restart;
  t.game.t_start = 10.0;
  const TeamPlan plan;
  const SkillSelector sel{SkillSelectorParams{}};
  PartTick<TakerStep> st = taker.tick(t.view, taker_inputs(10.2, plan, sel));
  EXPECT_EQ(st.status, PartStatus::Running);
  EXPECT_EQ(st.intent.intent.action, ActionKind::SetPlayPosition);
  EXPECT_EQ(st.diag.robot, 4);
  st = taker.tick(t.view, taker_inputs(10.6, plan, sel));
  EXPECT_EQ(st.status, PartStatus::Running);
  EXPECT_EQ(st.intent.intent.action, ActionKind::Shoot);
  EXPECT_TRUE(taker.state().kick.pending);  // the part kept its own state
  EXPECT_TRUE(st.diag.decided.empty());     // a penalty is direct: no push or pass to decide
  // Seen leaving (0.3 m from its spot at 5 m/s).
  t.ball(t.game.set_piece.ball + V2(0.0, 0.3), V2(0.0, 5.0));
  st = taker.tick(t.view, taker_inputs(10.7, plan, sel));
  EXPECT_EQ(st.status, PartStatus::Passed);
  EXPECT_EQ(st.diag.reason, "kick_seen");
  ASSERT_TRUE(st.intent.confirmed);
  EXPECT_DOUBLE_EQ(st.intent.confirmed->t, 10.6);
  EXPECT_DOUBLE_EQ(st.intent.confirmed->speed, t.p.kick.shoot_speed);
  EXPECT_TRUE(taker.state().kick.kicked);
}

// The ball in play with the shot still pending: the shot went (counted once), and the taker is
// locked for agents.set_play.retouch_lock (the rule's time), released once that time is over.
TEST(RestartTakerPart, InPlayItsPendingKickCountsAndItIsLockedForTheRetouchTime) {
  test::TeamFixture t;
  penalty_by_4(t);
  RestartTaker taker(t.p.set_play);
  taker.choose(t.view);
  t.game.phase = Phase::Restart;
  t.game.t_start = 10.0;
  const TeamPlan plan;
  const SkillSelector sel{SkillSelectorParams{}};
  taker.tick(t.view, taker_inputs(10.6, plan, sel));
  ASSERT_TRUE(taker.state().kick.pending);
  const std::optional<SentKick> went = taker.on_in_play(10.8, true);
  ASSERT_TRUE(went);
  EXPECT_DOUBLE_EQ(went->t, 10.6);
  EXPECT_TRUE(went->restart_filters);
  EXPECT_EQ(taker.locked(), 4);
  EXPECT_DOUBLE_EQ(taker.lock().until, 10.8 + t.p.set_play.retouch_lock);
  const Scene& coordinator = t.scene(1);
  taker.watch_lock(t.view, 10.8 + 0.5 * t.p.set_play.retouch_lock, coordinator);
  EXPECT_EQ(taker.locked(), 4);
  taker.watch_lock(t.view, 10.8 + t.p.set_play.retouch_lock, coordinator);
  EXPECT_EQ(taker.locked(), 0);
  // Confirmed: the kick is not counted again.
  EXPECT_FALSE(taker.on_in_play(14.0, true));
}

// At an own corner pinned to the push the taker's diagnostics name the restart it chose.
TEST(RestartTakerPart, ItsDiagnosticsNameThePlayItChose) {
  test::TeamFixture t;
  const V2 ball(6.75, 10.75);
  own_set_piece(t, RefboxCommandKind::Corner, ball, Phase::Positioning);
  t.place(3, V2(1.0, 8.0), 0.0);
  t.place(4, ball + V2(0.3, 0.3), -2.5);
  t.set_pose[2].pos = V2(1.0, 8.0);
  RestartTaker taker(t.p.set_play);
  taker.choose(t.view);
  ASSERT_EQ(taker.id(), 4);
  t.game.phase = Phase::Restart;
  t.game.t_start = 10.0;
  const SkillSelector sel{SkillSelectorParams{}};
  const PartTick<TakerStep> push =
      taker.tick(t.view, taker_inputs(11.0, TeamPlan{}, sel, CornerStrategy::Push));
  EXPECT_EQ(push.diag.decided, "push");
  EXPECT_EQ(push.status, PartStatus::Running);  // its kick waits for the pusher
  const PartTick<TakerStep> pass =
      taker.tick(t.view, taker_inputs(11.0, TeamPlan{}, sel, CornerStrategy::Handle));
  EXPECT_EQ(pass.diag.decided, "pass");
}

// ---- the corner play ----------------------------------------------------------------------------

// The CORNER for the team starts a new decision at its time; another set piece leaves the decision
// (the benchmark reads it after the corner) but not the receiver's spot or the active play; a
// phase change that gives no set piece changes nothing.
TEST(CornerPlayPart, ResetsOnANewSetPieceByItsRule) {
  test::TeamFixture t;
  const TeamFrame frame(Team::Home);
  CornerPlayPart corner(t.p.set_play, frame);
  TakerStep taken;
  CornerDecision d;
  d.t = 3.0;
  d.chosen = Skill::Pass;
  taken.corner_decision = d;
  taken.decision = RestartKickChoice{};
  taken.corner = true;
  EXPECT_TRUE(corner.on_taker(taken));  // a new decision: the taker's selector follows it
  EXPECT_TRUE(corner.state().active);
  EXPECT_TRUE(corner.shoots_after_reception());  // the pass play's receiver shoots
  for (PhaseChange c : kAllChanges) {
    if (c == PhaseChange::SetPieceGiven) continue;
    corner.reset({c, t.game, 4.0});
    EXPECT_TRUE(corner.state().active);
    EXPECT_TRUE(corner.state().decision.made());
  }
  GamePhase free_kick;
  free_kick.set_piece.kind = RefboxCommandKind::Freekick;
  free_kick.set_piece.ours = true;
  corner.reset({PhaseChange::SetPieceGiven, free_kick, 5.0});
  EXPECT_FALSE(corner.state().active);
  EXPECT_FALSE(corner.shoots_after_reception());
  EXPECT_TRUE(corner.state().decision.made());
  EXPECT_FALSE(corner.state().receiver.spot_set);
  GamePhase own_corner = free_kick;
  own_corner.set_piece.kind = RefboxCommandKind::Corner;
  corner.reset({PhaseChange::SetPieceGiven, own_corner, 6.0});
  EXPECT_FALSE(corner.state().decision.made());
  EXPECT_DOUBLE_EQ(corner.state().t_given, 6.0);
  // A taker step without a corner decision is no new decision.
  EXPECT_FALSE(corner.on_taker(TakerStep{}));
}

// With agents.set_play.corner_decide setup, the receiver stands at its nominal spot and the play
// waits agents.set_play.corner_decide_delay (0.25 s) after the CORNER; then it is decided there
// (passed, before START, pinned to the push here), and the diagnostics name the play.
TEST(CornerPlayPart, ASetupDecisionIsDueAfterTheDelayThenPassed) {
  test::TeamFixture t;
  t.p.set_play.corner_decide = CornerDecide::Setup;
  const V2 ball(6.75, 10.75), nominal(1.0, 8.0);
  own_set_piece(t, RefboxCommandKind::Corner, ball, Phase::Positioning);
  t.place(3, nominal, 0.0);
  t.place(4, ball + V2(0.3, 0.3), -2.5);
  const TeamFrame frame(Team::Home);
  CornerPlayPart corner(t.p.set_play, frame);
  corner.set_strategy(CornerStrategy::Push);
  corner.reset({PhaseChange::SetPieceGiven, t.game, 2.0});
  const SkillSelector sel{SkillSelectorParams{}};
  const PartTick<CornerSpot> early = corner.tick(t.view, {2.2, 3, nominal, 4, true, &sel});
  EXPECT_EQ(early.status, PartStatus::Running);
  EXPECT_FALSE(early.intent.decided);
  EXPECT_TRUE(early.diag.decided.empty());
  EXPECT_EQ(early.intent.spot, nominal);  // a pending setup decision: the nominal spot
  const PartTick<CornerSpot> due = corner.tick(t.view, {2.3, 3, nominal, 4, true, &sel});
  EXPECT_EQ(due.status, PartStatus::Passed);
  EXPECT_TRUE(due.intent.decided);
  EXPECT_EQ(due.diag.decided, "push");
  EXPECT_EQ(due.diag.robot, 3);
  EXPECT_TRUE(corner.state().decision.at_setup);
  EXPECT_DOUBLE_EQ(corner.state().decision.t, 2.3);
  EXPECT_EQ(corner.state().decision.chosen, Skill::Push);
  EXPECT_EQ(due.intent.spot, corner.state().receiver.spot);
  // Decided once: the next tick only places the receiver.
  EXPECT_FALSE(corner.tick(t.view, {2.4, 3, nominal, 4, true, &sel}).intent.decided);
}

// ---- the attacker main and the goalkeeper -------------------------------------------------------

// A corner's receiver must shoot from its reception until the next set piece; no other phase
// change forgets it.
TEST(AttackerMainPart, ACornerReceiverMustShootUntilTheNextSetPiece) {
  test::TeamFixture t;
  AttackerMain attacker(t.p.skill_selector);
  attacker.on_corner_reception(3);
  for (PhaseChange c : kAllChanges) {
    if (c == PhaseChange::SetPieceGiven) continue;
    attacker.reset({c, t.game, 1.0});
    EXPECT_EQ(attacker.state().must_shoot, 3);
  }
  attacker.reset({PhaseChange::SetPieceGiven, t.game, 2.0});
  EXPECT_EQ(attacker.state().must_shoot, 0);
}

// A shot the reactive layer fired for the corner's receiver is its shot (as one it kicked at a
// tick of its own): it no longer must shoot; another robot's shot changes nothing.
TEST(AttackerMainPart, AFiredArmedShotIsTheCornerReceiversShot) {
  test::TeamFixture t;
  AttackerMain attacker(t.p.skill_selector);
  attacker.on_corner_reception(3);
  attacker.on_shot_fired(2);
  EXPECT_EQ(attacker.state().must_shoot, 3);
  attacker.on_shot_fired(3);
  EXPECT_EQ(attacker.state().must_shoot, 0);
}

// Holding the ball with only the pass weighted, the attacker main kicks the pass to the free
// team-mate at once: passed, its diagnostics naming the action; the plan is the pass's.
TEST(AttackerMainPart, PassedOnTheTickItKicks) {
  test::TeamFixture t;
  const V2 self(-3.0, 2.0), mate(2.0, 7.0);
  const double heading = std::atan2(mate.y() - self.y(), mate.x() - self.x());
  t.place(3, mate, 0.0);
  t.place(2, self, heading, true);
  t.ball(mouth_at(t.p.robot, self, heading));
  SkillSelectorParams w;
  w.weights = {0.0, 1.0, 0.0, 0.0, 0.0, 0.0};  // pass only
  AttackerMain attacker(w);
  BallHandlingClock clock;
  clock.had_ball = true;
  clock.catch_pos = t.scene(2).ball.pos;
  clock.still_since = 1.0;
  const SkillSelector sel{w};
  const TeamPlan plan;
  const PartTick<AttackerStep> st =
      attacker.tick(t.view, {1.0, 2, plan, sel, ActionKind::Idle, true, clock, 0});
  EXPECT_EQ(st.status, PartStatus::Passed);
  EXPECT_EQ(st.diag.reason, "kicked");
  EXPECT_EQ(st.diag.decided, "pass");
  EXPECT_EQ(st.diag.robot, 2);
  EXPECT_EQ(st.intent.plan.receiver, 3);
  EXPECT_EQ(attacker.state().cached_for, 2);  // it keeps its rated candidates
}

// A shot on the own goal is saved (named "keeper_save"); the save holds over a tick without the
// shot, but not across a STOP: the game stood still in between.
TEST(GoalkeeperPart, ASaveHoldsWithinPlayAndEndsOnAStop) {
  test::TeamFixture t;
  Goalkeeper keeper(t.p.goalkeeper);
  t.ball(V2(0.0, -5.0), V2(0.5, -5.0));
  const PartTick<BehaviourStep> saving = keeper.tick(t.scene(1), ActionKind::KeeperCover, 1.0);
  EXPECT_EQ(saving.intent.action, ActionKind::KeeperSave);
  EXPECT_EQ(saving.diag.decided, "keeper_save");
  EXPECT_EQ(keeper.save(1).held, 1.0);
  t.ball(V2(0.3, -6.0), V2(0.0, 0.5));  // turned away: no shot any more
  keeper.reset({PhaseChange::Resumed, t.game, 1.02});
  EXPECT_EQ(keeper.tick(t.scene(1), ActionKind::KeeperSave, 1.05).intent.action,
            ActionKind::KeeperSave);
  keeper.reset({PhaseChange::Stopped, t.game, 1.06});
  EXPECT_EQ(keeper.save(1).held, kLongAgo);
  EXPECT_EQ(keeper.tick(t.scene(1), ActionKind::KeeperSave, 1.07).intent.action,
            ActionKind::KeeperCover);
}
