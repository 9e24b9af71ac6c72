// The team's pass plan (agents/team_plan.h): its kick bookkeeping, one mechanism for restart and
// normal-play kicks; the push's anchor; the pusher's readiness (§3.2); the receiver's and the
// passer's steps; team-mates keeping out of the shot lane.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "agents/ball_actions.h"
#include "agents/shot_lane.h"
#include "agents/team_plan.h"
#include "team_fixture.h"
#include "test_random.h"

using namespace mslsim;
using namespace mslsim::agents;

TEST(TeamPlan, APushPlanAndAPassPlan) {
  const TeamPlan push = push_plan(4, 3, V2(6.5, 10.5), V2(1, 8), V2(0.4, 11), V2(1.5, 7), true);
  EXPECT_EQ(push.kind, TeamPlan::Kind::Push);
  EXPECT_EQ(push.passer, 4);
  EXPECT_EQ(push.receiver, 3);
  EXPECT_EQ(push.push.shooter, V2(6.5, 10.5));
  EXPECT_EQ(push.push.shooter_id, 4);
  EXPECT_EQ(push.push.planned_poi, V2(1, 8));
  EXPECT_EQ(push.push.spot, V2(1.5, 7));
  EXPECT_EQ(push.spot, V2(1.5, 7));
  EXPECT_TRUE(push.push.forced);
  EXPECT_FALSE(push.shot);
  const TeamPlan pass = receive_plan(2, 5, V2(-1, 6));
  EXPECT_EQ(pass.kind, TeamPlan::Kind::Receive);
  EXPECT_EQ(pass.spot, V2(-1, 6));
  EXPECT_FALSE(pass.lob_catch);
}

// A kick marks the plan shot with its time, speed and direction (the kicker's heading); the
// passer's own pose replaces the plan's shooter only when the kick says so (normal play).
TEST(TeamPlan, AKickMarksThePlanShot) {
  const TeamPlan plan = push_plan(4, 3, V2(6.5, 10.5), V2(1, 8), V2(0.4, 11), V2(1.5, 7), false);
  const double heading = std::atan2(-2.5, -5.5);
  const TeamPlan restart = plan_shot(plan, SentKick{12.0, 7.5, heading, std::nullopt, true});
  EXPECT_TRUE(restart.shot);
  EXPECT_TRUE(restart.push.shot);
  EXPECT_DOUBLE_EQ(restart.t_shot, 12.0);
  EXPECT_DOUBLE_EQ(restart.push.sight.t_kick, 12.0);
  EXPECT_DOUBLE_EQ(restart.push.sight.kick_speed, 7.5);
  EXPECT_NEAR(restart.push.sight.kick_dir.norm(), 1.0, 1e-12);
  EXPECT_NEAR(std::atan2(restart.push.sight.kick_dir.y(), restart.push.sight.kick_dir.x()), heading,
              1e-12);
  EXPECT_EQ(restart.push.shooter, V2(6.5, 10.5));
  // The same kick in normal play, from where the passer stands: only the shooter differs.
  const TeamPlan normal = plan_shot(plan, SentKick{12.0, 7.5, heading, V2(6.0, 10.0), true});
  EXPECT_EQ(normal.push.shooter, V2(6.0, 10.0));
  EXPECT_EQ(normal.push.sight.kick_dir, restart.push.sight.kick_dir);
  EXPECT_DOUBLE_EQ(normal.push.sight.t_kick, restart.push.sight.t_kick);
  // No plan, nothing to mark.
  EXPECT_FALSE(plan_shot(TeamPlan{}, SentKick{1.0, 1.0, 0.0, std::nullopt, false}).shot);
}

// A restart kick: commanded (pending, the goal kept to repeat), then seen leaving (kicked); what
// it reports is the command's time, speed and heading, and the filters are told.
TEST(TeamPlan, ARestartKickFromCommandToSight) {
  MotionGoal g;
  g.kick = true;
  g.kick_speed = 6.0;
  const RestartKick sent = send_restart_kick(RestartKick{}, 3.0, g, 1.25);
  EXPECT_TRUE(sent.pending);
  EXPECT_FALSE(sent.kicked);
  EXPECT_TRUE(sent.goal.kick);
  const RestartKick seen = confirm_restart_kick(sent);
  EXPECT_FALSE(seen.pending);
  EXPECT_TRUE(seen.kicked);
  const SentKick k = seen.sent();
  EXPECT_DOUBLE_EQ(k.t, 3.0);
  EXPECT_DOUBLE_EQ(k.speed, 6.0);
  EXPECT_DOUBLE_EQ(k.heading, 1.25);
  EXPECT_FALSE(k.from);
  EXPECT_TRUE(k.restart_filters);
}

// The line of a push starts at the pusher's fixed spot: the planned push's spot, or its corner
// spot while an own corner is positioned or restarted; else where the team-mate is.
TEST(TeamPlan, ThePushAnchor) {
  test::TeamFixture t;
  t.place(3, V2(1.0, 7.5), 0.0);
  const RobotTrack& m = t.scene(2).mates[2];
  EXPECT_EQ(push_anchor(m, TeamPlan{}, t.game, t.roles, t.set_pose).pos, V2(1.0, 7.5));
  const TeamPlan plan = push_plan(2, 3, V2(6.5, 10.5), V2(1, 8), V2(0.4, 11), V2(1.2, 7.0), false);
  EXPECT_EQ(push_anchor(m, plan, t.game, t.roles, t.set_pose).pos, V2(1.2, 7.0));
  t.game.phase = Phase::Restart;
  t.game.set_piece.kind = RefboxCommandKind::Corner;
  t.game.set_piece.ours = true;
  t.set_pose[2].pos = V2(0.8, 8.0);
  EXPECT_EQ(push_anchor(m, TeamPlan{}, t.game, t.roles, t.set_pose).pos, V2(0.8, 8.0));
  t.game.phase = Phase::Play;
  EXPECT_EQ(push_anchor(m, TeamPlan{}, t.game, t.roles, t.set_pose).pos, V2(1.0, 7.5));
}

// §3.2: the pusher is ready when it stands still in the pre-orientation pose of the planned
// push (the pose preorient_pose gives), within agents.push.ready_dist and ready_angle.
TEST(TeamPlan, ThePusherIsReadyInItsPoseAndStill) {
  test::TeamFixture t;
  const V2 from(6.5, 10.5), poi(1.0, 8.6), target(0.4, 11.0);
  PushTask task;
  task.shooter = from;
  task.planned_poi = poi;
  task.target = target;
  const SurfacePose sp = preorient_pose(task, 0.0, t.p);
  t.place(3, sp.pose.pos, sp.pose.heading);
  EXPECT_TRUE(pusher_ready(task, t.scene(3), from, poi, target));
  t.place(3, sp.pose.pos + V2(0.3, 0.0), sp.pose.heading);
  EXPECT_FALSE(pusher_ready(task, t.scene(3), from, poi, target));  // off its pose
  t.place(3, sp.pose.pos, sp.pose.heading + 0.2);
  EXPECT_FALSE(pusher_ready(task, t.scene(3), from, poi, target));  // not turned
  t.place(3, sp.pose.pos, sp.pose.heading);
  t.scene(3).self.vel = V2(1.0, 0.0);
  EXPECT_FALSE(pusher_ready(task, t.scene(3), from, poi, target));  // moving
}

// The passer after its kick goes back to the assist spot (no second touch); the receiver of a
// pass holding the ball ends the plan.
TEST(TeamPlan, ThePassersAndTheReceiversSteps) {
  test::TeamFixture t;
  const TeamPlan plan =
      plan_shot(receive_plan(2, 3, V2(1, 7)), SentKick{1.0, 5.0, 0.0, V2(5, 5), false});
  t.place(2, V2(5, 5), 0.0);
  const PlanStep passer = plan_step(plan, t.scene(2), false, t.assist);
  EXPECT_EQ(passer.intent.action, ActionKind::AssistPosition);
  EXPECT_EQ(passer.intent.goal.target, t.assist.get());
  EXPECT_EQ(passer.plan.kind, TeamPlan::Kind::Receive);
  t.place(3, V2(1, 7), 0.0, true);
  t.ball(mouth_at(t.p.robot, V2(1, 7), 0.0));
  const PlanStep receiver = plan_step(plan, t.scene(3), false, t.assist);
  EXPECT_TRUE(receiver.received);
  EXPECT_EQ(receiver.plan.kind, TeamPlan::Kind::None);
}

// Property: a team-mate bound across the ball holder's way to the goal stops at its edge (the
// target it heads for is never inside the shot triangle grown by the housing's reach), and one
// doing something else is left alone.
TEST(TeamPlan, TeamMatesKeepOutOfTheShotLane) {
  test::TeamFixture t;
  test::Noise n(9);
  const double post = 0.5 * t.f.goal_width - t.f.goal_post_radius;
  const double margin = t.p.robot.radius + t.p.robot.ball_radius + t.p.motion.obstacle_clearance;
  for (int k = 0; k < 300; ++k) {
    const V2 ball(n.uniform(-4, 4), n.uniform(2, 7));
    t.ball(ball);
    ShotLane lane{ball, V2(-post, t.f.half_length()), V2(post, t.f.half_length()), margin};
    const V2 from(ball.x() - 3.0, n.uniform(ball.y(), 10.0));
    if (shot_lane_distance(lane, from) < margin) continue;
    t.place(3, from, 0.0);
    MotionGoal g;
    g.target = V2(ball.x() + 3.0, from.y());
    const V2 to = shot_lane_target(g, ActionKind::AssistPosition, t.scene(3), 2, TeamPlan{});
    EXPECT_GE(shot_lane_distance(lane, to), margin - 1e-6) << k;
    EXPECT_EQ(shot_lane_target(g, ActionKind::Receive, t.scene(3), 2, TeamPlan{}), g.target);
    EXPECT_EQ(shot_lane_target(g, ActionKind::AssistPosition, t.scene(3), std::nullopt, TeamPlan{}),
              g.target);
  }
}
