// The attacker main (agents/attacker_main.h): each candidate's viability and score, the choice
// with the weights, the rule limits on the carried ball, and what it does without the ball.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "agents/attacker_main.h"
#include "agents/ball_actions.h"
#include "team_fixture.h"
#include "test_random.h"

using namespace mslsim;
using namespace mslsim::agents;

namespace {

constexpr int idx(Skill s) { return static_cast<int>(s); }
constexpr double kUp = 0.5 * std::numbers::pi;

std::array<RobotTrack, kRobotsPerTeam> anchors_of(const Scene& s) { return s.mates; }

// The attacker main (robot 2) at `pos` holding the ball, facing the opponent goal.
void holds_ball(test::TeamFixture& t, const V2& pos) {
  const double heading = heading_to(pos, V2(0.0, t.f.half_length()));
  t.place(2, pos, heading, true);
  t.ball(mouth_at(t.p.robot, pos, heading));
}

AttackerStep step(test::TeamFixture& t, const SkillSelector& sel, const BallHandlingClock& clock,
                  AttackerMainState state = {}, const TeamPlan& plan = TeamPlan{}, int locked = 0) {
  return attacker_main_step(t.view, {1.0, 2, plan, sel, ActionKind::Idle, true, clock, locked},
                            std::move(state));
}

}  // namespace

// Shoot is viable from the opponent half with the goal mouth open and scores higher nearer the
// goal; from the own half there is no goal (docs/design.md §3b), so it is not viable.
TEST(AttackerMain, ShootIsViableInTheOpponentHalfAndScoresByDistance) {
  test::TeamFixture t;
  holds_ball(t, V2(0.0, 6.0));
  const double near =
      rate_candidates(t.scene(2), 0.0, anchors_of(t.scene(2))).rankings[idx(Skill::Shoot)];
  holds_ball(t, V2(0.0, 2.0));
  const double far =
      rate_candidates(t.scene(2), 0.0, anchors_of(t.scene(2))).rankings[idx(Skill::Shoot)];
  holds_ball(t, V2(0.0, -2.0));
  const double own =
      rate_candidates(t.scene(2), 0.0, anchors_of(t.scene(2))).rankings[idx(Skill::Shoot)];
  EXPECT_GT(near, far);
  EXPECT_GT(far, 0.0);
  EXPECT_EQ(own, 0.0);
}

// A pass is viable only to a field player whose lane is free; with every flat lane blocked, a
// lob over the blocker becomes the pass candidate; nobody to pass to, no pass and no push.
TEST(AttackerMain, ThePassCandidateFlatOrLobbed) {
  test::TeamFixture t;
  holds_ball(t, V2(-3.0, 2.0));
  AttackerCandidates c = rate_candidates(t.scene(2), 0.0, anchors_of(t.scene(2)));
  EXPECT_EQ(c.rankings[idx(Skill::Pass)], 0.0);
  EXPECT_EQ(c.pass_mate, 0);
  EXPECT_EQ(c.rankings[idx(Skill::Push)], 0.0);
  t.place(3, V2(2.0, 7.0), 0.0);
  c = rate_candidates(t.scene(2), 0.0, anchors_of(t.scene(2)));
  EXPECT_GT(c.rankings[idx(Skill::Pass)], 0.0);
  EXPECT_EQ(c.pass_mate, 3);
  EXPECT_FALSE(c.lob.found);
  // An opponent in the middle of the lane: the flat pass is blocked; too short a pass to lob
  // over it (the lob's apex at 7 m is below the robots' height plus the clearance).
  t.opponent(V2(-0.5, 4.5));
  EXPECT_EQ(pass_ranking(t.scene(2), V2(-3.0, 2.0), t.scene(2).mates[2]), 0.0);
  c = rate_candidates(t.scene(2), 0.0, anchors_of(t.scene(2)));
  EXPECT_EQ(c.rankings[idx(Skill::Pass)], 0.0);
  EXPECT_FALSE(c.lob.found);
}

// A 12 m pass blocked by an opponent 2.7 m out goes over it as a lob pass (its first flight
// peaks at about 1.4 m, above the robots' 0.8 m plus the clearance): the pass candidate is the
// lob's ranking, to the same team-mate.
TEST(AttackerMain, ABlockedPassIsLobbedOverTheBlocker) {
  test::TeamFixture t;
  const V2 from(-3.0, -2.0), to(3.0, 8.3923);
  t.place(3, to, 0.0);
  holds_ball(t, from);
  t.opponent(from + (to - from).normalized() * 2.7);
  EXPECT_EQ(pass_ranking(t.scene(2), from, t.scene(2).mates[2]), 0.0);
  const AttackerCandidates c = rate_candidates(t.scene(2), 0.0, anchors_of(t.scene(2)));
  ASSERT_TRUE(c.lob.found);
  EXPECT_EQ(c.pass_mate, 3);
  EXPECT_GT(c.lob.ranking, 0.0);
  EXPECT_DOUBLE_EQ(c.rankings[idx(Skill::Pass)], c.lob.ranking);
  EXPECT_GT(c.lob.catchable_from, 0.5 * (to - from).norm());  // taken where the bounces are low
}

// The dribble candidate is not viable once the rule's dribble limit is used up.
TEST(AttackerMain, DribbleIsNotViableBeyondTheLimit) {
  test::TeamFixture t;
  holds_ball(t, V2(0.0, 2.0));
  EXPECT_GT(rate_candidates(t.scene(2), 0.0, anchors_of(t.scene(2))).rankings[idx(Skill::Dribble)],
            0.0);
  EXPECT_EQ(rate_candidates(t.scene(2), t.p.skill_selector.dribble_limit, anchors_of(t.scene(2)))
                .rankings[idx(Skill::Dribble)],
            0.0);
}

// The weights steer the choice: with the shot weighted down to nothing and the dribble up, a robot
// free before an open goal dribbles; at the rule's dribble limit it shoots anyway.
TEST(AttackerMain, TheWeightsChooseAndTheRuleLimitsTheDribble) {
  test::TeamFixture t;
  holds_ball(t, V2(0.0, 3.0));
  SkillSelectorParams w;
  w.weights = {0.0, 0.0, 1.0, 0.0, 0.0, 0.0};  // dribble only
  const SkillSelector sel(w);
  BallHandlingClock clock;
  clock.had_ball = true;
  clock.catch_pos = t.scene(2).ball.pos;
  clock.still_since = 1.0;
  AttackerStep st = step(t, sel, clock);
  ASSERT_TRUE(st.intent.choice);
  EXPECT_EQ(st.intent.choice->skill, Skill::Dribble);
  EXPECT_EQ(st.intent.action, ActionKind::Dribble);
  EXPECT_FALSE(st.kick);
  // Carried to the limit: the dribble is no option (0), nothing ranks, so the ball is shot.
  clock.catch_pos = t.scene(2).ball.pos - V2(0.0, t.p.skill_selector.dribble_limit);
  st = step(t, sel, clock);
  EXPECT_EQ(st.intent.action, ActionKind::Shoot);
}

// A corner receiver that must shoot (ball handling at a corner) shoots whatever ranks; once it
// kicks it is no longer bound.
TEST(AttackerMain, ACornerReceiverMustShoot) {
  test::TeamFixture t;
  holds_ball(t, V2(0.5, 7.0));
  t.place(3, V2(-2.0, 8.0), 0.0);
  AttackerMainState state;
  state.must_shoot = 2;
  BallHandlingClock clock;
  clock.had_ball = true;
  clock.catch_pos = t.scene(2).ball.pos;
  clock.still_since = 1.0;
  const AttackerStep st = step(t, SkillSelector{SkillSelectorParams{}}, clock, state);
  ASSERT_TRUE(st.intent.choice);
  EXPECT_EQ(st.intent.choice->skill, Skill::Shoot);
  EXPECT_EQ(st.intent.action, ActionKind::Shoot);
  EXPECT_EQ(st.state.must_shoot, st.intent.goal.kick ? 0 : 2);
}

// A flat pass kicked in normal play marks the plan's kick from the passer's own pose; the
// team's filters are told only of a push pass (agents/team_plan.h SentKick).
TEST(AttackerMain, AKickedPassStartsThePlanAndReportsTheKick) {
  test::TeamFixture t;
  const V2 self(-3.0, 2.0), mate(2.0, 7.0);
  t.place(3, mate, 0.0);
  t.place(2, self, heading_to(self, mate), true);
  t.ball(mouth_at(t.p.robot, self, heading_to(self, mate)));
  SkillSelectorParams w;
  w.weights = {0.0, 1.0, 0.0, 0.0, 0.0, 0.0};  // pass only
  BallHandlingClock clock;
  clock.had_ball = true;
  clock.catch_pos = t.scene(2).ball.pos;
  clock.still_since = 1.0;
  const AttackerStep st = step(t, SkillSelector{w}, clock);
  EXPECT_EQ(st.intent.action, ActionKind::Pass);
  EXPECT_EQ(st.plan.kind, TeamPlan::Kind::Receive);
  EXPECT_EQ(st.plan.receiver, 3);
  ASSERT_TRUE(st.intent.goal.kick);
  ASSERT_TRUE(st.kick);
  EXPECT_EQ(*st.kick->from, self);
  EXPECT_FALSE(st.kick->restart_filters);
  EXPECT_DOUBLE_EQ(st.kick->speed, st.intent.goal.kick_speed);
}

// Without the ball: a ball rolling at the robot is received; a still ball is gone for; the
// taker under its retouch lock keeps off it; a passer that lost the ball drops its plan.
TEST(AttackerMain, WithoutTheBall) {
  test::TeamFixture t;
  t.place(2, V2(0.0, 3.0), -kUp);
  const BallHandlingClock clock;
  const SkillSelector sel{SkillSelectorParams{}};
  t.ball(V2(0.0, 7.0), V2(0.0, -4.0));
  EXPECT_EQ(step(t, sel, clock).intent.action, ActionKind::Receive);
  t.ball(V2(2.0, 5.0));
  EXPECT_EQ(step(t, sel, clock).intent.action, ActionKind::InterceptBall);
  EXPECT_EQ(step(t, sel, clock, {}, TeamPlan{}, 2).intent.action, ActionKind::AssistPosition);
  const TeamPlan planned = receive_plan(2, 3, V2(1, 7));
  EXPECT_EQ(step(t, sel, clock, {}, planned).plan.kind, TeamPlan::Kind::None);
}
