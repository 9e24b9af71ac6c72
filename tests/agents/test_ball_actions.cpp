// The actions at the ball (agents/ball_actions.h) against hand-worked geometry, the rulebook's
// kicker and seeded random cases.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "agents/ball_actions.h"
#include "team_fixture.h"
#include "test_random.h"

using namespace mslsim;
using namespace mslsim::agents;

namespace {
constexpr double kPi = std::numbers::pi;
}  // namespace

// (3.5), (3.6) by a second method: the ball kicked at kick_speed_for rolls `dist` under the
// constant deceleration, integrated in small steps, and still has the wanted speed there.
TEST(BallActions, KickSpeedArrivesWithTheWantedSpeed) {
  test::Noise n(101);
  for (int k = 0; k < 200; ++k) {
    const double dist = n.uniform(0.5, 12.0), arrival = n.uniform(0.5, 4.0),
                 bdf = n.uniform(-1.5, -0.3);
    const double v0 = kick_speed_for(dist, arrival, bdf, 0.0, 100.0);
    double x = 0.0, v = v0;
    const double dt = 1e-5;
    while (x < dist) {
      x += v * dt + 0.5 * bdf * dt * dt;
      v += bdf * dt;
    }
    EXPECT_NEAR(v, arrival, 2e-3) << "dist " << dist << " bdf " << bdf;
  }
  // The kicker's range clamps it.
  EXPECT_DOUBLE_EQ(kick_speed_for(60.0, 3.0, -0.6, 2.0, 8.0), 8.0);  // sqrt(9 + 72) = 9 m/s wanted
  EXPECT_DOUBLE_EQ(kick_speed_for(0.1, 0.5, -0.6, 2.0, 8.0), 2.0);
}

TEST(BallActions, TheMouthIsAheadOfTheCentreByTheFrontFaceAndABallRadius) {
  const RobotBelief r;
  const V2 m = mouth_at(r, V2(1.0, 2.0), 0.5 * kPi);
  EXPECT_NEAR(m.x(), 1.0, 1e-12);
  EXPECT_NEAR(m.y(), 2.0 + 0.258 + 0.11, 1e-12);  // docs/design.md §3: front face at x = +0.258
}

// A robot holding the ball turns in place and kicks once its heading is within
// agents.kick.aim_tolerance of the aim, at no more than the kicker's top speed.
TEST(BallActions, AimAndKickWithTheBallKicksOnlyWhenAimed) {
  test::TeamFixture t;
  const V2 aim(0.0, 11.0);
  for (const double off : {0.0, 0.04, 0.06, 0.5}) {
    const V2 self(2.0, 6.0);
    t.place(2, self, heading_to(self, aim) + off, true);
    t.ball(mouth_at(t.p.robot, self, heading_to(self, aim) + off));
    const MotionGoal g = aim_and_kick(t.scene(2), aim, 12.0, 0.0);
    EXPECT_EQ(g.target, self);  // turning in place
    EXPECT_NEAR(g.heading, heading_to(self, aim), 1e-12);
    EXPECT_EQ(g.kick, off <= t.p.kick.aim_tolerance) << off;
    if (g.kick) {
      EXPECT_DOUBLE_EQ(g.kick_speed, t.p.robot.max_kick_speed);  // 12 m/s asked, 10 m/s possible
    }
  }
}

// Deciding on events, a shot not yet aimed with the ball held is armed for the reactive layer
// with its aim, speed and lob; aimed, it is a kick as at every tick; without the ball, or at
// every tick (each tick a deliberation), nothing is armed and the goal is aim_and_kick's.
TEST(BallActions, ArmShotArmsOnlyAnUnaimedHeldShotOnEvents) {
  test::TeamFixture t;
  const V2 aim(0.0, 11.0), self(2.0, 6.0);
  const double want = heading_to(self, aim);
  for (const Deliberation mode : {Deliberation::EveryTick, Deliberation::OnEvents})
    for (const bool held : {false, true})
      for (const double off : {0.0, 0.3}) {
        t.p.rates.deliberation = mode;
        t.place(2, self, want + off, held);
        t.ball(mouth_at(t.p.robot, self, want + off));
        const MotionGoal kicked = aim_and_kick(t.scene(2), aim, 12.0, 0.6);
        const MotionGoal g = arm_shot(kicked, t.scene(2), 12.0, 0.6);
        const bool armed = mode == Deliberation::OnEvents && held && !kicked.kick;
        EXPECT_EQ(g.kick_armed, armed) << to_string(mode) << " held " << held << " off " << off;
        EXPECT_EQ(g.kick, kicked.kick);
        EXPECT_EQ(g.heading, kicked.heading);
        if (armed) {
          EXPECT_NEAR(g.kick_heading, want, 1e-12);
          EXPECT_DOUBLE_EQ(g.kick_speed, t.p.robot.max_kick_speed);  // 12 asked, 10 possible
          EXPECT_DOUBLE_EQ(g.kick_lob_angle, 0.6);
        } else {
          EXPECT_EQ(g.kick_speed, kicked.kick_speed);
        }
      }
}

// The armed shot fires exactly where aim_and_kick would kick the held ball: within
// agents.kick.aim_tolerance of its heading, across the +-pi seam as well; never without the
// ball, unarmed, or already kicking (a second method: aim_and_kick itself at the same pose).
TEST(BallActions, AnArmedShotFiresWhereAimAndKickWouldKick) {
  test::TeamFixture t;
  t.p.rates.deliberation = Deliberation::OnEvents;
  test::Noise n(707);
  const V2 self(-1.0, 4.0);
  for (int k = 0; k < 400; ++k) {
    const double aim_heading = n.uniform(-kPi, kPi);
    const V2 aim = self + V2(std::cos(aim_heading), std::sin(aim_heading)) * 5.0;
    // Start well off the aim: armed, not kicked.
    t.place(2, self, aim_heading + 0.5, true);
    t.ball(mouth_at(t.p.robot, self, aim_heading + 0.5));
    const MotionGoal g = arm_shot(aim_and_kick(t.scene(2), aim, 8.0, 0.0), t.scene(2), 8.0, 0.0);
    ASSERT_TRUE(g.kick_armed);
    // Then the robot at another heading: does the armed shot fire, would aim_and_kick kick?
    const double theta = std::remainder(aim_heading + n.uniform(-0.12, 0.12), 2.0 * kPi);
    t.place(2, self, theta, true);
    t.ball(mouth_at(t.p.robot, self, theta));
    const bool kicks = aim_and_kick(t.scene(2), aim, 8.0, 0.0).kick;
    EXPECT_EQ(armed_shot_fires(g, t.scene(2).self, t.p.kick), kicks) << theta - aim_heading;
    SelfState without = t.scene(2).self;
    without.has_ball = false;
    EXPECT_FALSE(armed_shot_fires(g, without, t.p.kick));
    MotionGoal unarmed = g;
    unarmed.kick_armed = false;
    EXPECT_FALSE(armed_shot_fires(unarmed, t.scene(2).self, t.p.kick));
    MotionGoal kicking = g;
    kicking.kick = true;
    EXPECT_FALSE(armed_shot_fires(kicking, t.scene(2).self, t.p.kick));
  }
}

// Without the ball the robot first goes round it to the approach point behind it (the ball an
// obstacle), then straight in; it kicks only lined up with the ball in reach.
TEST(BallActions, AimAndKickWithoutTheBallGoesBehindItFirst) {
  test::TeamFixture t;
  const V2 ball(0.0, 5.0), aim(0.0, 11.0);  // the aim straight ahead (+y)
  const double mouth = t.p.robot.front_offset + t.p.robot.ball_radius;
  t.ball(ball);
  // In front of the ball (between it and the aim): not lined up.
  t.place(2, V2(0.0, 6.5), -0.5 * kPi);
  MotionGoal g = aim_and_kick(t.scene(2), aim, 5.0, 0.0);
  EXPECT_NEAR((g.target - V2(0.0, 5.0 - mouth - t.p.kick.approach_dist)).norm(), 0.0, 1e-12);
  EXPECT_TRUE(g.avoid_extra);
  EXPECT_EQ(g.extra.centre, ball);
  EXPECT_FALSE(g.kick);
  // Behind it on the line, facing the aim, mouth on the ball: into it by the reach, and kick.
  t.place(2, V2(0.0, 5.0 - mouth), 0.5 * kPi);
  g = aim_and_kick(t.scene(2), aim, 5.0, 0.0);
  EXPECT_NEAR((g.target - V2(0.0, 5.0 - mouth + t.p.kick.reach)).norm(), 0.0, 1e-12);
  EXPECT_FALSE(g.avoid_obstacles);
  EXPECT_DOUBLE_EQ(g.speed_limit, t.p.robot.with_ball_forward);
  EXPECT_TRUE(g.kick);
  EXPECT_DOUBLE_EQ(g.kick_speed, 5.0);
  // A lob keeps its angle.
  EXPECT_DOUBLE_EQ(aim_and_kick(t.scene(2), aim, 5.0, 0.6).kick_lob_angle, 0.6);
}

// Hand-worked: lined up means behind the ball on the line, within `across` of it, and no
// farther back than the approach point (mouth + approach_dist + arrive tolerance = 0.818 m).
TEST(BallActions, LinedUpBehindHandWorked) {
  const AgentParams p;
  const V2 ball(0.0, 0.0), dir(0.0, 1.0);
  EXPECT_TRUE(lined_up_behind(V2(0.0, -0.5), ball, dir, 0.11, p));
  EXPECT_TRUE(lined_up_behind(V2(0.1, -0.8), ball, dir, 0.11, p));
  EXPECT_FALSE(lined_up_behind(V2(0.0, -0.83), ball, dir, 0.11, p));  // too far back
  EXPECT_FALSE(lined_up_behind(V2(0.12, -0.5), ball, dir, 0.11, p));  // beside the line
  EXPECT_FALSE(lined_up_behind(V2(0.0, 0.5), ball, dir, 0.11, p));    // in front
}

// The zone round the ball is as wide as the final approach less the robot's radius and the
// arrive tolerance (0.258 + 0.11 + 0.4 - 0.3 - 0.05 = 0.418 m), and near the ball (within
// 2 x 0.768 + 0.3 m) the robot goes no faster than it may carry the ball.
TEST(BallActions, AvoidBallHandWorked) {
  const AgentParams p;
  const MotionGoal near = avoid_ball(MotionGoal{}, V2(0, 0), V2(1.8, 0.0), p);
  EXPECT_TRUE(near.avoid_extra);
  EXPECT_NEAR(near.extra.radius, 0.418, 1e-12);
  EXPECT_DOUBLE_EQ(near.speed_limit, p.robot.with_ball_forward);
  const MotionGoal far = avoid_ball(MotionGoal{}, V2(0, 0), V2(1.9, 0.0), p);
  EXPECT_TRUE(std::isinf(far.speed_limit));
}

// The taker's way to its place behind the placed ball: from the wrong side round the ball to
// the approach point; once lined up, straight to its place, slowly.
TEST(BallActions, ApproachPlacedBallGoesRoundTheBall) {
  const AgentParams p;
  const V2 ball(6.5, 10.5);
  MotionGoal place;
  place.target = V2(6.0, 10.0);  // its place: the ball is played from there through the ball
  const V2 dir = (ball - place.target).normalized();
  const double mouth = p.robot.front_offset + p.robot.ball_radius;
  const MotionGoal wrong = approach_placed_ball(place, ball, V2(7.0, 11.0), p);
  EXPECT_NEAR((wrong.target - (ball - dir * (mouth + p.kick.approach_dist))).norm(), 0.0, 1e-12);
  EXPECT_TRUE(wrong.avoid_extra);
  const MotionGoal lined = approach_placed_ball(place, ball, ball - dir * 0.6, p);
  EXPECT_EQ(lined.target, place.target);
  EXPECT_FALSE(lined.avoid_extra);
  EXPECT_DOUBLE_EQ(lined.speed_limit, p.robot.with_ball_forward);
}

// A push pass waits for a tight aim (agents.kick.push_aim_tolerance) and a settled rotation
// (agents.kick.push_aim_omega).
TEST(BallActions, PushPassAimedNeedsATightSettledAim) {
  test::TeamFixture t;
  const V2 self(6.0, 10.0), poi(1.0, 8.0);
  t.place(2, self, heading_to(self, poi) + 0.01, true);
  EXPECT_TRUE(push_pass_aimed(t.scene(2), 0.05, poi));
  EXPECT_FALSE(push_pass_aimed(t.scene(2), 0.2, poi));
  t.place(2, self, heading_to(self, poi) + 0.03, true);
  EXPECT_FALSE(push_pass_aimed(t.scene(2), 0.0, poi));
}

// The kicker sees its kick gone when the ball moves away from it faster than
// agents.kick.detect_speed; a held ball or one coming back is not gone.
TEST(BallActions, BallLeftWhenMovingAwayFastEnough) {
  test::TeamFixture t;
  t.place(2, V2(0, 0), 0.0);
  t.ball(V2(0.5, 0.0), V2(3.0, 0.0));
  EXPECT_TRUE(ball_left(t.scene(2)));
  t.ball(V2(0.5, 0.0), V2(-3.0, 0.0));
  EXPECT_FALSE(ball_left(t.scene(2)));
  t.ball(V2(0.5, 0.0), V2(0.5, 0.0));
  EXPECT_FALSE(ball_left(t.scene(2)));
  t.place(2, V2(0, 0), 0.0, true);
  t.ball(V2(0.5, 0.0), V2(3.0, 0.0));
  EXPECT_FALSE(ball_left(t.scene(2)));
}
