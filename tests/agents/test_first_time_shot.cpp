// The first-time shot (agents/first_time_shot.h): its angle, its ranking and the pose it meets
// the pass in, worked by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "agents/first_time_shot.h"
#include "matches/config/agent_params.h"

using namespace mslsim;
using namespace mslsim::agents;

namespace {

struct Fixture {
  AgentParams p = agent_params(Config::defaults());
  FieldGeometry f = kFieldMsl2024;
  Scene s;
  Fixture() {
    p.handling.first_time_shot = true;
    s.field = &f;
    s.params = &p;
    s.self_id = 3;
    s.self.pos = V2(0.0, 7.6);
    for (int i = 0; i < kRobotsPerTeam; ++i) s.mates[i].id = i + 1;
  }
};

}  // namespace

TEST(FirstTimeShot, TheAngleIsBetweenTheWayBackAlongThePassAndTheAim) {
  // A pass rolling in -x met at the origin: the way back is +x.
  EXPECT_NEAR(first_time_angle(V2(-1.0, 0.0), V2(0.0, 0.0), V2(0.0, 1.0)), std::numbers::pi / 2,
              1e-12);
  EXPECT_NEAR(first_time_angle(V2(-1.0, 0.0), V2(0.0, 0.0), V2(1.0, 1.0)), std::numbers::pi / 4,
              1e-12);
  EXPECT_NEAR(first_time_angle(V2(-1.0, 0.0), V2(0.0, 0.0), V2(1.0, -1.0)), std::numbers::pi / 4,
              1e-12);
  EXPECT_NEAR(first_time_angle(V2(-1.0, 0.0), V2(0.0, 0.0), V2(-1.0, 0.0)), std::numbers::pi,
              1e-12);
}

TEST(FirstTimeShot, TheRankingIsThePartialRankingOfTheAngleTimesTheOpenGoal) {
  const PartialRankingParams r{1.0, 1.0};
  // (3.2): 1 - x / zero_at.
  EXPECT_NEAR(first_time_ranking(0.5, 1.0, r), 0.5, 1e-12);
  EXPECT_NEAR(first_time_ranking(0.25, 0.5, r), 0.375, 1e-12);
  EXPECT_EQ(first_time_ranking(1.2, 1.0, r), 0.0);
}

TEST(FirstTimeShot, APassFromBesideTheGoalIsKickedOnFacingTheAim) {
  Fixture fx;
  // The pass comes from (1.8, 10.3) to the meeting point (0, 7.6): the way back is
  // atan2(2.7, 1.8) = 0.983 rad; the open goal's middle (0, 11) lies at pi / 2, 0.588 rad away.
  const V2 meet(0.0, 7.6);
  const V2 u = (meet - V2(1.8, 10.3)).normalized();
  fx.s.self.theta = std::numbers::pi / 2;
  const FirstTimeShot ft = first_time_shot(fx.s, meet, u);
  EXPECT_NEAR(ft.aim.x(), 0.0, 1e-12);
  // Ranking (3.2) with zero at 1 rad, the goal fully open: 1 - 0.588 = 0.412 > first_time_min 0.3.
  EXPECT_NEAR(ft.ranking, 1.0 - (std::numbers::pi / 2 - std::atan2(2.7, 1.8)), 1e-9);
  EXPECT_TRUE(ft.take);
  EXPECT_NEAR(ft.heading, std::numbers::pi / 2, 1e-12);
  // The mouth on the meeting point: the centre front_offset + ball radius behind it along the
  // heading.
  EXPECT_NEAR(ft.goal.target.x(), 0.0, 1e-12);
  EXPECT_NEAR(ft.goal.target.y(), 7.6 - (fx.p.robot.front_offset + fx.p.robot.ball_radius), 1e-12);
  EXPECT_TRUE(ft.goal.kick);  // aimed: the kicker is armed
  EXPECT_NEAR(ft.goal.kick_speed, fx.p.kick.shoot_speed, 1e-12);
  // Not yet facing the aim: met the same way, the kicker not armed.
  fx.s.self.theta = 0.0;
  EXPECT_FALSE(first_time_shot(fx.s, meet, u).goal.kick);
}

TEST(FirstTimeShot, APassFromBehindIsNotShotFirstTime) {
  Fixture fx;
  // From the own half straight up the field: the way back points away from the goal (angle pi).
  const FirstTimeShot ft = first_time_shot(fx.s, V2(0.0, 7.6), V2(0.0, 1.0));
  EXPECT_EQ(ft.ranking, 0.0);
  EXPECT_FALSE(ft.take);
}
