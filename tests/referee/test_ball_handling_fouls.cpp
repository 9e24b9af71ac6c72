// Ball handling (docs/design.md §3b): at most 1/3 of the ball's diameter inside the housing's
// convex hull, dribbling at most 3 m from the catch point (2 m backwards), holding at standstill at
// most 1 s. The hull depth is checked against hand-placed balls in front of known faces over
// many random robot poses.
#include <algorithm>
#include <cmath>
#include <random>

#include "tests/referee/referee_test_util.h"

namespace mslsim::referee::test {
namespace {

constexpr double kPi = 3.141592653589793;

// A uniform double in [lo, hi) from raw 64-bit draws (portable across standard libraries).
double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

Vec2 to_global(Pose r, Vec2 local) {
  const double c = std::cos(r.theta), s = std::sin(r.theta);
  return {r.x + c * local.x - s * local.y, r.y + s * local.x + c * local.y};
}

TEST(HullIntrusion, FrontAndBackFacesOverRandomPoses) {
  std::mt19937_64 rng(20260412);
  for (int i = 0; i < 1000; ++i) {
    const Pose r{uniform(rng, -10, 10), uniform(rng, -6, 6), uniform(rng, -kPi, kPi)};
    // Up to 0.14 m: beyond that, with the centre inside the hull near a front corner, the
    // slanted face next to the front face becomes the nearer one.
    const double depth = uniform(rng, 0.0, 0.14);
    const double lateral = uniform(rng, -0.06, 0.06);  // within the front face (|y| <= 0.066)
    // Front face x = +0.258: the ball centre at 0.258 + R - depth lies `depth` inside.
    Vec2 ball = to_global(r, {0.258 + kBallRadius - depth, lateral});
    EXPECT_NEAR(hull_intrusion(r, ball, kBallRadius), depth, 1e-9);
    // Flat back x = -0.259 (|y| <= 0.150), the ball centre still behind it (deeper, a slanted
    // back face would be nearer).
    const double back_depth = std::min(depth, 0.1);
    ball = to_global(r, {-0.259 - kBallRadius + back_depth, lateral});
    EXPECT_NEAR(hull_intrusion(r, ball, kBallRadius), back_depth, 1e-9);
  }
}

TEST(HullIntrusion, BallClearOfTheHullOrPastAVertex) {
  const Pose r{1.0, 2.0, 0.3};
  EXPECT_EQ(hull_intrusion(r, to_global(r, {0.258 + kBallRadius + 0.01, 0.0}), kBallRadius), 0.0);
  EXPECT_EQ(hull_intrusion(r, {5.0, 5.0}, kBallRadius), 0.0);
  // Beyond the front-left vertex (0.258, 0.066), inside its normal cone (between the front
  // face's normal at 0 rad and the next face's at atan2(0.042, 0.111) = 0.362 rad): the
  // distance to the vertex decides.
  const Vec2 v{0.258, 0.066};
  const double d = 0.09;
  const Vec2 local{v.x + d * std::cos(0.2), v.y + d * std::sin(0.2)};
  EXPECT_NEAR(hull_intrusion(r, to_global(r, local), kBallRadius), kBallRadius - d, 1e-9);
  // The ball centre deep inside (at the robot centre): radius plus the nearest face's depth.
  EXPECT_GT(hull_intrusion(r, {r.x, r.y}, kBallRadius), kBallRadius + 0.2);
}

TEST(HullIntrusion, TheRuleLimitIsAThirdOfTheDiameter) {
  const double limit = 2.0 * kBallRadius / 3.0;  // 0.0733 m
  const Pose r{0.0, 0.0, 0.0};
  EXPECT_LT(hull_intrusion(r, {0.258 + kBallRadius - 0.07, 0.0}, kBallRadius), limit);
  EXPECT_GT(hull_intrusion(r, {0.258 + kBallRadius - 0.08, 0.0}, kBallRadius), limit);
}

TEST(Dribble, DistanceAndBackwardPart) {
  EXPECT_NEAR(dribble_distance({1.0, 1.0}, {4.0, 5.0}), 5.0, 1e-12);
  // Heading +y; moving to -y is backwards, sideways is not.
  EXPECT_NEAR(backward_dribble({0.0, 0.0}, {0.0, -2.5}, kPi / 2), 2.5, 1e-12);
  EXPECT_NEAR(backward_dribble({0.0, 0.0}, {3.0, 0.0}, kPi / 2), 0.0, 1e-12);
  EXPECT_NEAR(backward_dribble({0.0, 0.0}, {0.0, 2.5}, kPi / 2), 0.0, 1e-12);
  // Mirrored: heading -y, moving to +y is backwards.
  EXPECT_NEAR(backward_dribble({0.0, 0.0}, {1.0, 2.0}, -kPi / 2), 2.0, 1e-12);
}

TEST(Dribble, StandingStill) {
  engine::RobotState r = robot(Team::Home, 2, {0, 0});
  EXPECT_TRUE(standing_still(r, 0.1, 0.2));
  r.vx = 0.08;
  r.vy = 0.08;  // 0.113 m/s
  EXPECT_FALSE(standing_still(r, 0.1, 0.2));
  r.vx = r.vy = 0.0;
  r.omega = 0.5;  // turning with the ball is motion
  EXPECT_FALSE(standing_still(r, 0.1, 0.2));
}

TEST(Charging, TheRobotDrivingIntoTheOtherIsTheOffender) {
  std::vector<engine::RobotState> rs = {
      robot(Team::Home, 2, {0.0, 0.0}, 0.0, {2.0, 0.0}),
      robot(Team::Away, 3, {0.5, 0.0}, 0.0, {-0.3, 0.0}),
      robot(Team::Away, 4, {0.5, 0.5}, 0.0, {0.0, 0.0}),
  };
  Vec2 where;
  auto off =
      charging_offender(contact(1.0, Team::Away, 3, Team::Home, 2, 2.3), rs, rs, 1.5, &where);
  ASSERT_TRUE(off.has_value());
  EXPECT_EQ(*off, (RobotRef{Team::Home, 2}));
  EXPECT_NEAR(where.x, 0.25, 1e-12);
  EXPECT_NEAR(where.y, 0.0, 1e-12);
  // Mirror: the away robot is the faster one.
  rs[0].vx = 0.2;
  rs[1].vx = -2.0;
  off = charging_offender(contact(1.0, Team::Home, 2, Team::Away, 3, 2.2), rs, rs, 1.5, &where);
  ASSERT_TRUE(off.has_value());
  EXPECT_EQ(*off, (RobotRef{Team::Away, 3}));
  // Below the threshold, or between team-mates: no foul.
  // After the collision both move together; the step before decides: the away robot was
  // standing, the home robot drove into it at 2 m/s.
  std::vector<engine::RobotState> after = rs, before = rs;
  after[0].vx = after[1].vx = 1.0;
  before[0].vx = 2.0;
  before[1].vx = 0.0;
  off = charging_offender(contact(1.0, Team::Away, 3, Team::Home, 2, 2.0), after, before, 1.5,
                          &where);
  ASSERT_TRUE(off.has_value());
  EXPECT_EQ(*off, (RobotRef{Team::Home, 2}));
  // A robot driving sideways past (no approach) is not the one charging.
  before[0].vx = 0.0;
  before[0].vy = 3.0;
  before[1].vx = -1.0;
  off = charging_offender(contact(1.0, Team::Home, 2, Team::Away, 3, 2.0), after, before, 1.5,
                          &where);
  ASSERT_TRUE(off.has_value());
  EXPECT_EQ(*off, (RobotRef{Team::Away, 3}));
  EXPECT_FALSE(
      charging_offender(contact(1.0, Team::Home, 2, Team::Away, 3, 1.4), rs, rs, 1.5, &where));
  EXPECT_FALSE(
      charging_offender(contact(1.0, Team::Away, 4, Team::Away, 3, 3.0), rs, rs, 1.5, &where));
}

}  // namespace
}  // namespace mslsim::referee::test
