// The scene's shared geometric queries: the open part of the goal mouth (goal_view).
#include <gtest/gtest.h>

#include <cmath>

#include "agents/scene.h"
#include "matches/config/agent_params.h"

using namespace mslsim;
using namespace mslsim::agents;

namespace {

struct ViewFixture {
  AgentParams p = agent_params(Config::defaults());
  FieldGeometry f = kFieldMsl2024;
  Scene s;
  ViewFixture() {
    s.field = &f;
    s.params = &p;
    s.self_id = 3;
    s.self.pos = V2(0.0, 8.0);
  }
  void mate_at(const V2& pos) { s.obstacles.push_back({pos, p.robot.radius}); }
  void opponent_at(const V2& pos) {
    s.opponents.push_back({pos, p.robot.radius});
    s.obstacles.push_back({pos, p.robot.radius});
  }
};

}  // namespace

TEST(GoalView, AnEmptyMouthIsOpenAndAimedAtItsMiddle) {
  ViewFixture fx;
  const GoalView v = goal_view(fx.s, fx.s.self.pos);
  EXPECT_DOUBLE_EQ(v.open_fraction, 1.0);
  EXPECT_NEAR(v.aim.x(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(v.aim.y(), fx.f.half_length());
}

TEST(GoalView, ATeamMateInTheLineBlocksTheShotLikeAnOpponent) {
  ViewFixture mate, opp;
  // 1.5 m ahead on the centre line: a housing of radius 0.3 plus the ball's 0.11 covers, at the
  // goal line 3 m away, |x| < 0.41 * 3 / 1.5 = 0.82 of the mouth (the mouth's aim points run
  // over +-(1.2 - 0.0625 - 0.11) = +-1.03 m): the middle samples are blocked, the outer open.
  mate.mate_at(V2(0.0, 9.5));
  opp.opponent_at(V2(0.0, 9.5));
  const GoalView vm = goal_view(mate.s, mate.s.self.pos);
  const GoalView vo = goal_view(opp.s, opp.s.self.pos);
  EXPECT_LT(vm.open_fraction, 0.5);
  EXPECT_GT(vm.open_fraction, 0.0);
  EXPECT_GT(std::abs(vm.aim.x()), 0.82);
  EXPECT_DOUBLE_EQ(vm.open_fraction, vo.open_fraction);
  EXPECT_DOUBLE_EQ(vm.aim.x(), vo.aim.x());
}

TEST(GoalView, TheRobotStandingAtTheViewpointIsTheShooterNotABlocker) {
  ViewFixture fx;
  // The view from a team-mate's own spot (the push target, a pass receiver's shot).
  const V2 spot(1.0, 8.5);
  fx.mate_at(spot);
  const GoalView v = goal_view(fx.s, spot);
  EXPECT_DOUBLE_EQ(v.open_fraction, 1.0);
}

TEST(GoalView, ThePusherAheadOfItsSpotDoesNotBlockItsOwnPush) {
  ViewFixture fx;
  // Team-mate 2 stands in its push pose 1 m ahead of its spot, on the line to the goal.
  const V2 spot(0.0, 8.0), pose(0.0, 9.0);
  fx.s.mates[1].id = 2;
  fx.s.mates[1].valid = true;
  fx.s.mates[1].pos = pose;
  fx.mate_at(pose);
  EXPECT_LT(goal_view(fx.s, spot).open_fraction, 1.0);
  const GoalView own = goal_view(fx.s, spot, 2);
  EXPECT_DOUBLE_EQ(own.open_fraction, 1.0);
  EXPECT_NEAR(own.aim.x(), 0.0, 1e-12);
}

// The scene's opponents are where they are now, not where the last (latency-old) frame saw
// them: an opponent driving at 3 m/s is 0.3 m on after 0.1 s.
TEST(Scene, OpponentsAreBroughtToNowWithTheirTrackedVelocity) {
  const AgentParams p = agent_params(Config::defaults());
  const FieldGeometry f = kFieldMsl2024;
  WorldModel wm(Team::Home, 4, p.worldmodel, p.model, p.robot);
  const double dt = 1.0 / 68.0, speed = 3.0;
  double t = 0.0;
  for (int k = 0; k < 120; ++k, t += dt) {  // long enough for the alpha-beta tracker to settle
    Observation o;
    o.t_capture = t;
    o.team = Team::Home;
    o.id = 4;
    o.self = Pose{-3.0, 0.0, 0.0};
    o.robots.push_back({Team::Away, 1, -4.0 + speed * t, 2.0, 0.0});
    wm.on_observation(o);
    wm.update(t);
  }
  const double t_seen = t - dt, now = t_seen + 0.1;
  wm.update(now);
  Scene s;
  build_scene(s, wm, now, p, f);
  ASSERT_EQ(s.opponents.size(), 1u);
  ASSERT_EQ(s.obstacle_vel.size(), s.obstacles.size());
  EXPECT_NEAR(s.opponents[0].centre.x(), -4.0 + speed * now, 0.01);
  EXPECT_NEAR(s.opponents[0].centre.y(), 2.0, 0.01);
  EXPECT_NEAR(s.obstacle_vel[0].x(), speed, 0.05);
  EXPECT_EQ(s.obstacles[0].centre, s.opponents[0].centre);
}
