#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "agents/world_model.h"
#include "test_random.h"

using namespace mslsim;
using namespace mslsim::agents;

namespace {

WorldModel make(Team team, int id, WorldModelParams p = WorldModelParams{}) {
  return WorldModel(team, id, p, ModelParams{}, RobotBelief{});
}

Observation frame(Team team, int id, double t, Pose self) {
  Observation o;
  o.t_capture = t;
  o.team = team;
  o.id = id;
  o.self = self;
  return o;
}

}  // namespace

TEST(WorldModel, ConvertsTheAwayObservationIntoItsTeamFrame) {
  WorldModel wm = make(Team::Away, 2);
  Observation o = frame(Team::Away, 2, 0.0, Pose{1.0, 3.0, -std::numbers::pi / 2});
  o.self_velocity = {0.0, -1.0};
  o.ball_seen = true;
  o.ball = {0.5, -4.0};
  o.robots.push_back({Team::Home, 7, 2.0, -6.0, 0.0});
  wm.on_observation(o);
  wm.update(0.0);
  EXPECT_NEAR(wm.self_pos().x(), -1.0, 1e-12);
  EXPECT_NEAR(wm.self_pos().y(), -3.0, 1e-12);
  EXPECT_NEAR(wm.self_theta(), std::numbers::pi / 2, 1e-12);  // facing the opponent goal
  EXPECT_NEAR(wm.self_vel().y(), 1.0, 1e-12);
  ASSERT_TRUE(wm.ball().valid);
  EXPECT_NEAR(wm.ball().pos.y(), 4.0, 1e-9);  // towards the home goal = +y for away
  int seen = 0;
  for (const auto& opp : wm.opponents())
    if (opp.valid) {
      ++seen;
      EXPECT_NEAR(opp.pos.y(), 6.0, 1e-12);
      EXPECT_EQ(opp.id, 7);
    }
  EXPECT_EQ(seen, 1);
}

TEST(WorldModel, ATeamMateSharesTheBallItSees) {
  WorldModel seer = make(Team::Home, 1), blind = make(Team::Home, 2);
  const double dt = 1.0 / 68.0;
  double t = 0.0;
  // The ball rolls +x at 2 m/s from (0, 0) with the believed BDF; only robot 1 sees it.
  auto ball_at = [](double tt) { return 2.0 * tt - 0.3 * tt * tt; };
  for (int k = 0; k < 40; ++k, t += dt) {
    Observation a = frame(Team::Home, 1, t, Pose{0, -2, 0});
    a.ball_seen = true;
    a.ball = {ball_at(t), 0.0};
    seer.on_observation(a);
    blind.on_observation(frame(Team::Home, 2, t, Pose{3, 3, 0}));
  }
  seer.update(t);
  blind.update(t);
  EXPECT_FALSE(blind.ball().valid);
  blind.on_packet(seer.make_packet(t));
  // Robot 2 learns robot 1's pose and the ball, predicted forward to its own time.
  const double later = t + 0.2;
  blind.update(later);
  ASSERT_TRUE(blind.ball().valid);
  EXPECT_FALSE(blind.ball().own);
  EXPECT_NEAR(blind.ball().pos.x(), ball_at(later), 0.05);
  EXPECT_TRUE(blind.teammates()[0].valid);
  EXPECT_NEAR(blind.teammates()[0].pos.y(), -2.0, 1e-9);
}

TEST(WorldModel, TheBallIsForgottenAfterTheTimeout) {
  WorldModel wm = make(Team::Home, 3);
  Observation o = frame(Team::Home, 3, 0.0, Pose{0, 0, 0});
  o.ball_seen = true;
  o.ball = {1.0, 1.0};
  wm.on_observation(o);
  wm.update(0.4);
  EXPECT_TRUE(wm.ball().valid);
  wm.update(0.6);  // timeout 0.5 s
  EXPECT_FALSE(wm.ball().valid);
}

TEST(WorldModel, InterceptedByOpponentFlagLatchesAndClears) {
  WorldModel wm = make(Team::Home, 4);
  const double dt = 1.0 / 68.0;
  double t = 0.0;
  // The ball rests at an opponent's mouth (0.35 m from its centre).
  for (int k = 0; k < 20; ++k, t += dt) {
    Observation o = frame(Team::Home, 4, t, Pose{-3, 0, 0});
    o.ball_seen = true;
    o.ball = {2.35, 3.0};
    o.robots.push_back({Team::Away, 1, 2.0, 3.0, 0.0});
    wm.on_observation(o);
    wm.update(t);
  }
  EXPECT_TRUE(wm.opponent_controls_ball());
  EXPECT_TRUE(wm.intercepted_by_opponent());
  // The ball rolls away from it quickly: no longer controlled, but the flag stays latched.
  for (int k = 0; k < 30; ++k, t += dt) {
    Observation o = frame(Team::Home, 4, t, Pose{-3, 0, 0});
    o.ball_seen = true;
    o.ball = {2.35 - 4.0 * (k + 1) * dt, 3.0};
    o.robots.push_back({Team::Away, 1, 2.0, 3.0, 0.0});
    wm.on_observation(o);
    wm.update(t);
  }
  EXPECT_FALSE(wm.opponent_controls_ball());
  EXPECT_TRUE(wm.intercepted_by_opponent());
  // Our robot captures it: cleared.
  Observation o = frame(Team::Home, 4, t, Pose{0, 3, 0});
  o.has_ball = true;
  wm.on_observation(o);
  wm.update(t);
  EXPECT_FALSE(wm.intercepted_by_opponent());
  EXPECT_EQ(wm.teammate_with_ball(), 4);
}

TEST(WorldModel, OnlineBdfEstimateReplacesTheBeliefWhenConfigured) {
  auto p = WorldModelParams{};
  p.bdf_estimate_use = true;
  WorldModel wm = make(Team::Home, 5, p);
  EXPECT_DOUBLE_EQ(wm.bdf(), -0.6);  // the belief until rolling was seen
  test::Noise n(9);
  const double dt = 1.0 / 68.0, true_bdf = -0.9;
  for (int roll = 0; roll < 3; ++roll) {
    const double t0 = 10.0 * roll;
    for (double s = 0.0; 3.0 + true_bdf * s > 0.1; s += dt) {
      Observation o = frame(Team::Home, 5, t0 + s, Pose{0, -5, 0});
      o.ball_seen = true;
      const double d = 3.0 * s + 0.5 * true_bdf * s * s;
      o.ball = {-2.0 + d + 0.03 * n.normal(), 0.03 * n.normal()};
      wm.on_observation(o);
    }
  }
  ASSERT_TRUE(wm.bdf_estimate().has_value());
  EXPECT_NEAR(wm.bdf(), true_bdf, 0.08);
}

// ---- WorldModel: the placed ball and the own pose over the latency ---------------------------

TEST(WorldModel, BallPlacedIsExactAndOlderSightingsAreStale) {
  WorldModel wm = make(Team::Home, 2);
  const double dt = 1.0 / 68.0;
  double t = 0.0;
  // The ball rolls along +x at 2 m/s before the placement.
  for (int k = 0; k < 20; ++k, t += dt) {
    Observation o = frame(Team::Home, 2, t, Pose{0, 0, 0});
    o.ball_seen = true;
    o.ball = {2.0 * t, 1.0};
    wm.on_observation(o);
  }
  wm.update(t);
  ASSERT_TRUE(wm.ball().valid);
  ASSERT_GT(wm.ball().vel.x(), 1.0);
  const double t_place = t + 0.05;
  const V2 placed(6.5, 10.5);
  wm.ball_placed(t_place, placed);
  wm.update(t_place);
  ASSERT_TRUE(wm.ball().valid);
  EXPECT_EQ(wm.ball().pos, placed);
  EXPECT_EQ(wm.ball().vel, V2::Zero());
  // A sighting captured before the placement (delivered late) does not move it ...
  Observation late = frame(Team::Home, 2, t_place - 0.02, Pose{0, 0, 0});
  late.ball_seen = true;
  late.ball = {2.0 * (t_place - 0.02), 1.0};
  wm.on_observation(late);
  wm.update(t_place + 0.1);
  ASSERT_TRUE(wm.ball().valid);
  EXPECT_EQ(wm.ball().pos, placed);
  EXPECT_EQ(wm.ball().vel, V2::Zero());
  // ... one captured after it does: the ball seen 10 cm further along x.
  Observation fresh = frame(Team::Home, 2, t_place + 0.12, Pose{6.0, 9.5, 0});  // near: small sigma
  fresh.ball_seen = true;
  fresh.ball = {placed.x() + 0.1, placed.y()};
  wm.on_observation(fresh);
  wm.update(t_place + 0.12);
  ASSERT_TRUE(wm.ball().valid);
  EXPECT_GT(wm.ball().pos.x(), placed.x() + 0.01);
  EXPECT_LE(wm.ball().pos.x(), placed.x() + 0.1 + 1e-9);
}

TEST(WorldModel, BallPlacedInTheAwayTeamsFrame) {
  // The position is given in the team frame: the away team's belief is exactly that point.
  WorldModel wm = make(Team::Away, 3);
  wm.on_observation(frame(Team::Away, 3, 0.0, Pose{1, 1, 0}));
  wm.ball_placed(0.1, V2(-6.5, 10.5));
  wm.update(0.3);
  ASSERT_TRUE(wm.ball().valid);
  EXPECT_EQ(wm.ball().pos, V2(-6.5, 10.5));
  EXPECT_EQ(wm.ball().vel, V2::Zero());
}

TEST(WorldModel, OwnPoseIsBroughtForwardOverTheLatency) {
  WorldModel wm = make(Team::Home, 2);
  Observation o = frame(Team::Home, 2, 1.0, Pose{1.0, 2.0, 0.3});
  o.self_velocity = {0.5, -1.0};
  o.self_omega = 0.4;
  wm.on_observation(o);
  wm.update(1.1);
  EXPECT_NEAR(wm.self_pos().x(), 1.05, 1e-12);
  EXPECT_NEAR(wm.self_pos().y(), 1.9, 1e-12);
  EXPECT_NEAR(wm.self_theta(), 0.34, 1e-12);
  EXPECT_NEAR((wm.teammates()[1].pos - wm.self_pos()).norm(), 0.0, 1e-12);
  // From the observation each time, not accumulated over updates: 0.25 s after it.
  wm.update(1.25);
  EXPECT_NEAR(wm.self_pos().x(), 1.125, 1e-12);
  EXPECT_NEAR(wm.self_pos().y(), 1.75, 1e-12);
  EXPECT_NEAR(wm.self_vel().x(), 0.5, 1e-12);  // the velocity itself is as observed
  // A new observation starts again from its own pose.
  wm.on_observation(frame(Team::Home, 2, 1.3, Pose{3.0, 3.0, 0.0}));
  wm.update(1.3);
  EXPECT_NEAR((wm.self_pos() - V2(3, 3)).norm(), 0.0, 1e-12);
}

TEST(WorldModel, OwnPoseLatencyInTheAwayTeamsFrame) {
  WorldModel wm = make(Team::Away, 4);
  Observation o = frame(Team::Away, 4, 2.0, Pose{1.0, 2.0, 0.0});
  o.self_velocity = {0.5, -1.0};
  wm.on_observation(o);
  wm.update(2.1);
  // Team frame = global rotated by pi: (-1, -2) moving (-0.5, 1).
  EXPECT_NEAR(wm.self_pos().x(), -1.05, 1e-12);
  EXPECT_NEAR(wm.self_pos().y(), -1.9, 1e-12);
}

TEST(WorldModel, OwnPoseLatencyRandom) {
  test::Noise n(112);
  for (int k = 0; k < 1000; ++k) {
    const Team team = k % 2 ? Team::Home : Team::Away;
    WorldModel wm = make(team, 1 + k % kRobotsPerTeam);
    const double t0 = n.uniform(0, 100), lag = n.uniform(0.0, 0.5);
    const Pose pose{n.uniform(-7, 7), n.uniform(-11, 11), n.uniform(-3, 3)};
    Observation o = frame(team, 1 + k % kRobotsPerTeam, t0, pose);
    o.self_velocity = {n.uniform(-4, 4), n.uniform(-4, 4)};
    wm.on_observation(o);
    wm.update(t0 + lag);
    const double sign = team == Team::Home ? 1.0 : -1.0;
    const V2 expected =
        sign * V2(pose.x + o.self_velocity.x * lag, pose.y + o.self_velocity.y * lag);
    EXPECT_NEAR((wm.self_pos() - expected).norm(), 0.0, 1e-9) << k;
  }
}
