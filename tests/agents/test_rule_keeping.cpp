// The rules the team keeps by itself (agents/rule_keeping.h) against the rulebook (docs/design.md
// §3b): the dribble distance, the hold-still budget, the retouch lock, one field robot in the own
// penalty area, the opponents' goal area, the placed ball's zone.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "agents/rule_keeping.h"
#include "team_fixture.h"
#include "test_random.h"

using namespace mslsim;
using namespace mslsim::agents;

namespace {

SelfState robot(const V2& pos, double theta, bool has_ball, const V2& vel = V2::Zero()) {
  return {pos, vel, theta, has_ball};
}

}  // namespace

// The catch point is where the ball was (at the mouth) when the robot caught it; it stays while
// the robot carries the ball, and the dribbled distance is the ball's from it.
TEST(RuleKeeping, TheCatchPointIsTheMouthAtTheCatch) {
  const AgentParams p;
  BallHandlingClock c;
  c = track_ball_handling(c, robot(V2(1, 1), 0.0, false), 0.0, 0.0, p);
  c = track_ball_handling(c, robot(V2(1, 1), 0.0, true), 0.0, 0.1, p);
  EXPECT_NEAR((c.catch_pos - V2(1.0 + 0.258 + 0.11, 1.0)).norm(), 0.0, 1e-12);
  c = track_ball_handling(c, robot(V2(2, 1), 0.0, true, V2(1, 0)), 0.0, 0.2, p);
  EXPECT_NEAR((c.catch_pos - V2(1.368, 1.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(dribbled(c, robot(V2(2, 1), 0.0, true), p.robot), 1.0, 1e-12);
  // Turning carries the ball too: a half turn in place moves it by twice the mouth distance.
  EXPECT_NEAR(dribbled(c, robot(V2(1, 1), std::numbers::pi, true), p.robot), 2.0 * 0.368, 1e-12);
}

// Holding the ball at standstill at most 1 s (docs/design.md §3b): the pass must go after
// agents.kick.hold_still_budget of standing (0.7 s); moving or turning resets the clock.
TEST(RuleKeeping, HoldStillBudget) {
  const AgentParams p;
  BallHandlingClock c;
  double t = 0.0;
  for (; t < 0.65; t += 0.01) c = track_ball_handling(c, robot(V2(0, 0), 0.0, true), 0.0, t, p);
  EXPECT_FALSE(must_release(c, t, p.kick));
  for (; t < 0.75; t += 0.01) c = track_ball_handling(c, robot(V2(0, 0), 0.0, true), 0.0, t, p);
  EXPECT_TRUE(must_release(c, t, p.kick));
  c = track_ball_handling(c, robot(V2(0, 0), 0.0, true), 0.5, t, p);  // turning: moving
  EXPECT_FALSE(must_release(c, t + 0.5, p.kick));
  c = track_ball_handling(c, robot(V2(0, 0), 0.0, true, V2(0.2, 0)), 0.0, t + 0.5, p);
  EXPECT_FALSE(must_release(c, t + 1.1, p.kick));
}

// Property: whatever the target, the ball at the mouth of the robot at the returned target
// (facing the goal) is never beyond agents.skill_selector.dribble_limit from its catch point, and
// a target within the limit is kept.
TEST(RuleKeeping, DribbleToNeverCarriesTheBallBeyondTheLimit) {
  const AgentParams p;
  test::Noise n(7);
  const V2 goal(0.0, 11.0);
  for (int k = 0; k < 1000; ++k) {
    BallHandlingClock c;
    c.had_ball = true;
    c.catch_pos = V2(n.uniform(-6, 6), n.uniform(-10, 9));
    const V2 self = c.catch_pos + V2(n.uniform(-1, 1), n.uniform(-1, 1));
    const V2 target = self + V2(n.uniform(-4, 4), n.uniform(-4, 4));
    const V2 out = dribble_to(c, target, self, goal, p);
    const double heading = std::atan2(goal.y() - self.y(), goal.x() - self.x());
    const double carried = (mouth_at(p.robot, out, heading) - c.catch_pos).norm();
    EXPECT_LE(carried, p.skill_selector.dribble_limit + 1e-9);
    if ((mouth_at(p.robot, target, heading) - c.catch_pos).norm() <=
        p.skill_selector.dribble_limit) {
      EXPECT_EQ(out, target);
    }
  }
}

// No second touch by the taker (docs/design.md §3b): it stays locked for
// agents.set_play.retouch_lock unless a team-mate has the ball or an opponent intercepted it.
TEST(RuleKeeping, RetouchLock) {
  const AgentParams p;
  const RetouchLock l = lock_taker(4, 10.0, p.set_play);
  EXPECT_EQ(l.id, 4);
  EXPECT_EQ(release_lock(l, 10.0 + p.set_play.retouch_lock - 0.01, false, false).id, 4);
  EXPECT_EQ(release_lock(l, 10.0 + p.set_play.retouch_lock, false, false).id, 0);
  EXPECT_EQ(release_lock(l, 10.5, true, false).id, 0);
  EXPECT_EQ(release_lock(l, 10.5, false, true).id, 0);
}

// At most one field robot in the own penalty area (docs/design.md §3b): three field robots sent
// into it in play, one keeps its target there (the attacker main going for the ball), the others
// are sent to the area's edge; the goalkeeper is not counted.
TEST(RuleKeeping, OneFieldRobotInTheOwnPenaltyArea) {
  test::TeamFixture t;
  const double front = -t.f.half_length() + t.f.penalty_area_depth;
  const GuardedArea area = guarded_area(t.f, t.p.defence.area_margin);
  std::array<RobotIntent, kRobotsPerTeam> intents{};
  for (int id = 2; id <= 4; ++id) {
    t.place(id, V2(-2.0 + id, front + 2.0), -0.5 * std::numbers::pi);
    intents[id - 1].goal.target = V2(-2.0 + id, front - 1.0);
  }
  t.place(5, V2(4.0, 0.0), 0.0);
  intents[4].goal.target = V2(4.0, 1.0);
  intents[0].goal.target = V2(0.0, -t.f.half_length() + 0.4);
  const AreaMoves moves = keep_penalty_area(intents, t.view, 0);
  EXPECT_FALSE(moves[0]);  // the goalkeeper
  EXPECT_FALSE(moves[1]);  // the attacker main: the urgent one
  EXPECT_FALSE(moves[4]);  // outside anyway
  for (int i : {2, 3}) {
    ASSERT_TRUE(moves[i]) << i;
    EXPECT_FALSE(inside(area, *moves[i])) << i;
  }
  // A standing robot sent out walks.
  RobotIntent standing;
  standing.stop = true;
  standing.action = ActionKind::Stop;
  const RobotIntent walking = walk_to(standing, V2(1, 2));
  EXPECT_FALSE(walking.stop);
  EXPECT_EQ(walking.action, ActionKind::MoveTo);
  EXPECT_EQ(walking.goal.target, V2(1, 2));
}

// No robot may stay in the opponents' goal area: a target inside it (grown by
// agents.motion.goal_area_margin) goes to its edge; a velocity command is left alone.
TEST(RuleKeeping, NoTargetInTheOpponentsGoalArea) {
  const AgentParams p;
  const FieldGeometry f = kFieldMsl2024;
  MotionGoal g;
  g.target = V2(0.0, f.half_length() - 0.2);
  const V2 out = goal_area_target(g, f, p.motion);
  EXPECT_NEAR(out.y(), f.half_length() - f.goal_area_depth - p.motion.goal_area_margin, 1e-12);
  g.velocity_mode = true;
  EXPECT_EQ(goal_area_target(g, f, p.motion), g.target);
  g.velocity_mode = false;
  g.target = V2(0.0, 5.0);
  EXPECT_EQ(goal_area_target(g, f, p.motion), g.target);
}

// The placed ball's zone, hand-worked for an own set piece (2 m + 0.3 m margin): half the
// margin inside the ring (2.15 m) less the robot radius and clearance (0.3 + 0.15 m) = 1.7 m.
TEST(RuleKeeping, SetPieceZoneHandWorked) {
  const AgentParams p;
  const strategy::Circle z = set_piece_zone(V2(6.5, 10.5), 2.3, p);
  EXPECT_EQ(z.centre, V2(6.5, 10.5));
  EXPECT_NEAR(z.radius, 1.7, 1e-12);
  EXPECT_TRUE(positions_for_set_piece(ActionKind::SetPlayPosition, Phase::Play));
  EXPECT_TRUE(positions_for_set_piece(ActionKind::KeeperCover, Phase::Positioning));
  EXPECT_FALSE(positions_for_set_piece(ActionKind::KeeperCover, Phase::Play));
  EXPECT_FALSE(positions_for_set_piece(ActionKind::Pass, Phase::Restart));
}
