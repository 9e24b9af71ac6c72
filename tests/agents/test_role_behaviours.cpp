// The roles without the ball (agents/role_behaviours.h) on hand-worked cases of the 2024 field
// (goal centre (0, -11), goal 2.4 m wide, penalty area 2.25 x 6.9 m) with the default
// parameters: the keeper on its line (agents.goalkeeper.line_depth 0.4 m) on the ball-goal line
// and where a shot crosses it; the defender main on the ball-goal line (block_dist 3.5 m) and out
// of the grown penalty area (area_margin 0.3 m) when the ball leaves room for it; the markers
// goal-side of the opponents nearest the own goal (mark_dist 1 m), only the first inside the
// area (the one-robot rule, docs/design.md §3b).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "agents/role_behaviours.h"
#include "team_fixture.h"

using namespace mslsim;
using namespace mslsim::agents;

namespace {

constexpr double kLineY = -11.0 + 0.4;         // the keeper's line
constexpr double kAreaHalfWidth = 3.45 + 0.3;  // the own penalty area grown by area_margin
constexpr double kAreaFrontY = -11.0 + 2.25 + 0.3;

bool in_grown_area(const V2& p) { return std::abs(p.x()) < kAreaHalfWidth && p.y() < kAreaFrontY; }

double heading(const V2& from, const V2& to) {
  return std::atan2(to.y() - from.y(), to.x() - from.x());
}

}  // namespace

// Covering: on the keeper's line where the ball-goal-centre line crosses it, facing the ball.
TEST(RoleBehaviours, TheKeeperCoversOnTheBallGoalLine) {
  test::TeamFixture t;
  t.ball(V2(3.0, 0.0));
  const BehaviourStep b = goalkeeper_step(t.scene(1));
  EXPECT_EQ(b.action, ActionKind::KeeperCover);
  EXPECT_NEAR(b.goal.target.x(), 3.0 * 0.4 / 11.0,
              1e-12);  // similar triangles from the goal centre
  EXPECT_NEAR(b.goal.target.y(), kLineY, 1e-12);
  EXPECT_NEAR(b.goal.heading, heading(b.goal.target, V2(3.0, 0.0)), 1e-12);
  EXPECT_FALSE(b.goal.avoid_obstacles);
  // A ball beside the goal would draw it past the post: it stops at cover_fraction (0.8) of the
  // goal's half width.
  t.ball(V2(6.5, -10.9));
  EXPECT_NEAR(goalkeeper_step(t.scene(1)).goal.target.x(), 0.8 * 1.2, 1e-12);
  // No ball seen: the centre of its line.
  for (Scene& s : t.scenes) s.ball.valid = false;
  EXPECT_EQ(goalkeeper_step(t.scene(1)).goal.target, V2(0.0, kLineY));
}

// A shot is a ball faster than shot_min_speed (1 m/s) heading between the posts (plus a ball
// radius) that rolls far enough (v^2 / (2 * 0.6 m/s^2)) to reach the goal line.
TEST(RoleBehaviours, AShotOnTheOwnGoal) {
  test::TeamFixture t;
  const Scene& k = t.scene(1);
  t.ball(V2(0.0, -5.0), V2(0.5, -5.0));  // crosses the goal line at x = 0.6
  EXPECT_TRUE(shot_on_own_goal(k));
  t.ball(V2(0.0, -5.0), V2(2.0, -5.0));  // at x = 2.4: past the post (1.2 + 0.11)
  EXPECT_FALSE(shot_on_own_goal(k));
  t.ball(V2(0.0, -5.0), V2(0.0, -2.0));  // stops after 3.3 m, 6 m from the line
  EXPECT_FALSE(shot_on_own_goal(k));
  t.ball(V2(0.0, -10.0), V2(0.0, -0.9));  // too slow to be a shot
  EXPECT_FALSE(shot_on_own_goal(k));
  t.ball(V2(0.0, -5.0), V2(0.5, 5.0));  // away from the goal
  EXPECT_FALSE(shot_on_own_goal(k));
}

// Saving: where the shot's straight path crosses the keeper's line, at full speed.
TEST(RoleBehaviours, TheKeeperSavesWhereTheShotCrossesItsLine) {
  test::TeamFixture t;
  t.ball(V2(0.0, -5.0), V2(0.5, -5.0));
  const BehaviourStep b = goalkeeper_step(t.scene(1));
  EXPECT_EQ(b.action, ActionKind::KeeperSave);
  EXPECT_NEAR(b.goal.target.x(), 0.5 * (kLineY + 5.0) / -5.0, 1e-12);  // 0.56
  EXPECT_NEAR(b.goal.target.y(), kLineY, 1e-12);
  EXPECT_EQ(b.goal.speed_limit, t.p.robot.max_speed);
}

// The save goes on towards where it aimed for agents.roles.action_hold (0.1 s) after the shot
// test last held, then the keeper covers again.
TEST(RoleBehaviours, ASaveHoldsForTheActionHold) {
  test::TeamFixture t;
  t.ball(V2(0.0, -5.0), V2(0.5, -5.0));
  const KeeperStep saving = keeper_step(t.scene(1), {}, ActionKind::KeeperCover, 1.0);
  ASSERT_EQ(saving.step.action, ActionKind::KeeperSave);
  EXPECT_EQ(saving.save.held, 1.0);
  t.ball(V2(0.3, -6.0), V2(0.0, 0.5));  // the ball turned away: no shot any more
  const KeeperStep held = keeper_step(t.scene(1), saving.save, ActionKind::KeeperSave, 1.05);
  EXPECT_EQ(held.step.action, ActionKind::KeeperSave);
  EXPECT_EQ(held.step.goal.target, saving.step.goal.target);
  const KeeperStep later = keeper_step(t.scene(1), saving.save, ActionKind::KeeperSave, 1.0 + 0.1);
  EXPECT_EQ(later.step.action, ActionKind::KeeperCover);
}

// A slow ball in the own penalty area is the keeper's when no robot is nearer to it; a moving
// ball (detect_speed 1 m/s), one outside the area, or one a team-mate or an opponent is nearer
// to, is not.
TEST(RoleBehaviours, TheKeeperTakesASlowBallInItsAreaWhenNearest) {
  test::TeamFixture t;
  t.place(1, V2(0.0, -10.5), 1.57);
  for (int id = 2; id <= kRobotsPerTeam; ++id) t.place(id, V2(id - 3.5, 0.0), 1.57);
  t.ball(V2(1.0, -9.5));
  EXPECT_TRUE(keeper_takes_ball(t.scene(1)));
  t.ball(V2(1.0, -9.5), V2(0.0, 1.2));
  EXPECT_FALSE(keeper_takes_ball(t.scene(1)));
  t.ball(V2(1.0, -8.0));  // beyond the area's front line at -8.75
  EXPECT_FALSE(keeper_takes_ball(t.scene(1)));
  t.ball(V2(1.0, -9.5));
  t.place(4, V2(1.2, -9.0), 1.57);
  EXPECT_FALSE(keeper_takes_ball(t.scene(1)));
  t.place(4, V2(0.5, 0.0), 1.57);
  t.opponent(V2(1.0, -9.0));
  EXPECT_FALSE(keeper_takes_ball(t.scene(1)));
}

// The defender main on the ball-goal line, block_dist from the goal centre (at most half way to
// the ball); when that spot is in the grown area and the ball leaves room (farther than
// mark_dist beyond the area's edge on that line), it stands at the edge instead.
TEST(RoleBehaviours, TheDefenderMainBlocksOnTheBallGoalLine) {
  test::TeamFixture t;
  t.ball(V2(0.0, 0.0));
  EXPECT_TRUE(block_spot(t.scene(4)).isApprox(V2(0.0, -7.5), 1e-12));
  t.ball(V2(0.0, -9.0));  // 2 m from the goal: half way, inside the area, no room beyond it
  EXPECT_TRUE(block_spot(t.scene(4)).isApprox(V2(0.0, -10.0), 1e-12));
  // Ball at (6, -10): the line leaves the grown area through its side x = 3.75, at
  // y = -11 + 3.75 / 6; the ball is 6.08 - 3.80 = 2.3 m beyond: room enough.
  t.ball(V2(6.0, -10.0));
  const V2 edge = block_spot(t.scene(4));
  EXPECT_NEAR(edge.x(), 3.75, 1e-9);
  EXPECT_NEAR(edge.y(), -11.0 + 3.75 / 6.0, 1e-9);
  EXPECT_FALSE(in_grown_area(edge));
  const BehaviourStep b = defender_block_step(t.scene(4));
  EXPECT_EQ(b.action, ActionKind::DefendBlock);
  EXPECT_EQ(b.goal.target, edge);
  EXPECT_NEAR(b.goal.heading, heading(edge, V2(6.0, -10.0)), 1e-12);
}

// Markers: goal-side of the opponents nearest the own goal, mark_dist (1 m) from them; the ball
// carrier (the opponent nearest the ball) is left to the others.
TEST(RoleBehaviours, MarkersStandGoalSideOfTheMostDangerousOpponents) {
  test::TeamFixture t;
  t.ball(V2(-3.0, 0.5));
  t.opponent(V2(-3.0, 0.0));  // the carrier
  t.opponent(V2(2.0, -5.0));
  const V2 to_goal = (V2(0.0, -11.0) - V2(2.0, -5.0)).normalized();
  EXPECT_TRUE(mark_spot(t.scene(5), 0).isApprox(V2(2.0, -5.0) + to_goal, 1e-12));
  // Nobody left for the second marker: beside the block spot, mark_dist to the side.
  const V2 block = block_spot(t.scene(5));
  EXPECT_TRUE(mark_spot(t.scene(5), 1).isApprox(block + V2(1.0, 0.0), 1e-12));
  const BehaviourStep b = defender_mark_step(t.scene(5), 0);
  EXPECT_EQ(b.action, ActionKind::DefendMark);
  EXPECT_EQ(b.goal.target, mark_spot(t.scene(5), 0));
}

// Two opponents deep in the own area: the first marker follows its man in, the second keeps to
// the area's edge (one field robot in the own penalty area).
TEST(RoleBehaviours, OnlyTheFirstMarkerFollowsIntoTheArea) {
  test::TeamFixture t;
  t.ball(V2(5.0, 5.0));
  t.opponent(V2(5.0, 5.2));  // the carrier
  t.opponent(V2(0.0, -9.5));
  t.opponent(V2(1.0, -9.0));
  const V2 first = mark_spot(t.scene(4), 0);
  EXPECT_TRUE(first.isApprox(V2(0.0, -10.5), 1e-12));
  EXPECT_TRUE(in_grown_area(first));
  const V2 second = mark_spot(t.scene(5), 1);
  EXPECT_FALSE(in_grown_area(second));
  EXPECT_LT((second - V2(1.0, -9.0)).norm(), 1.0 + 0.6);  // still near its man, at the edge
}

// Each field role gets its behaviour; the keeper and the attacker main are not field roles here.
TEST(RoleBehaviours, FieldRolesDispatch) {
  test::TeamFixture t;
  t.ball(V2(-2.0, 3.0));
  t.opponent(V2(1.0, -4.0));
  t.opponent(V2(-1.0, -6.0));
  AssistSpot assist;
  assist.refresh(t.scene(3));
  EXPECT_EQ(field_role_step(Role::DefenderMain, t.scene(4), assist).action,
            ActionKind::DefendBlock);
  const BehaviourStep m0 = field_role_step(Role::DefenderAssist, t.scene(5), assist);
  EXPECT_EQ(m0.action, ActionKind::DefendMark);
  EXPECT_EQ(m0.goal.target, mark_spot(t.scene(5), 0));
  EXPECT_EQ(field_role_step(Role::DefenderAssist2, t.scene(5), assist).goal.target,
            mark_spot(t.scene(5), 1));
  const BehaviourStep a = field_role_step(Role::AttackerAssist, t.scene(3), assist);
  EXPECT_EQ(a.action, ActionKind::AssistPosition);
  EXPECT_EQ(a.goal.target, assist.get());
  EXPECT_NEAR(a.goal.heading, heading(assist.get(), V2(-2.0, 3.0)), 1e-12);
  EXPECT_EQ(field_role_step(Role::Goalkeeper, t.scene(1), assist).action, ActionKind::Stop);
  EXPECT_EQ(field_role_step(Role::AttackerMain, t.scene(2), assist).action, ActionKind::Stop);
}

// The attacker assist's spot lies in the opponent half, out of the opponents' goal area and a
// robot radius inside the lines, and off the ball holder's way to the goal; over seeded random
// balls and opponents.
TEST(RoleBehaviours, TheAssistSpotStaysInTheOpponentHalfOffTheShotLane) {
  std::mt19937 rng(28);
  std::uniform_real_distribution<double> x(-6.0, 6.0), y(-2.0, 9.0);
  for (int n = 0; n < 40; ++n) {
    test::TeamFixture t;
    const V2 ball(x(rng), y(rng));
    t.ball(ball);
    for (int k = 0; k < 3; ++k) t.opponent(V2(x(rng), y(rng)));
    const V2 spot = assist_spot(t.scene(3));
    EXPECT_GE(spot.y(), 0.0) << n;
    EXPECT_LE(spot.y(), 11.0 - 0.75 - t.p.robot.radius + 1e-9) << n;
    EXPECT_LE(std::abs(spot.x()), 7.0 - t.p.robot.radius + 1e-9) << n;
    // Not inside the shot lane: the segment ball -> goal centre, a housing and a ball wide.
    const V2 goal(0.0, 11.0);
    const V2 d = goal - ball;
    const double s = std::clamp((spot - ball).dot(d) / d.squaredNorm(), 0.0, 1.0);
    EXPECT_GT((spot - (ball + s * d)).norm(), t.p.robot.radius + t.p.robot.ball_radius - 1e-9) << n;
  }
}
