// The push's aim past the keeper (agents/keeper_aim.h) against keepers placed by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "agents/keeper_aim.h"

using namespace mslsim;
using namespace mslsim::agents;

namespace {

// A push from (0.5, 8) towards the goal line y = 11 of a 2.4 m goal, a keeper of the default
// reach and reaction on its line (0.4 m in front of the goal line).
KeeperAimInput input() {
  KeeperAimInput in;
  in.poi = V2(0.0, 8.0);
  in.ball_speed = 5.0;
  in.t_to_push = 0.4;
  in.keeper = V2(0.0, 10.6);
  in.reach = 0.41;
  in.reaction = 0.2;
  in.keeper_vmax = 5.0;
  in.keeper_amax = 2.5;
  in.goal_line_y = 11.0;
  in.goal_half_width = 1.2;
  in.inset = 0.25;
  in.samples = 17;
  in.ball_radius = 0.11;
  return in;
}

}  // namespace

TEST(KeeperAim, ReachFromRestIsTheBangBangDistance) {
  // 0.5 a t^2 while accelerating: 0.5 * 2.5 * 0.4^2 = 0.2 m.
  EXPECT_NEAR(reach_from_rest(0.4, 5.0, 2.5), 0.2, 1e-12);
  // vmax after vmax / a = 2 s (5 m), then vmax: 5 + 5 * 1 = 10 m at 3 s.
  EXPECT_NEAR(reach_from_rest(3.0, 5.0, 2.5), 10.0, 1e-12);
  EXPECT_EQ(reach_from_rest(-0.1, 5.0, 2.5), 0.0);  // still reacting
}

TEST(KeeperAim, AStandingKeeperWithoutDriveLeavesItsDistanceToThePathLessItsReach) {
  KeeperAimInput in = input();
  in.keeper_amax = 0.0;  // it cannot move: the margin is geometry alone
  in.keeper = V2(0.0, 10.6);
  const V2 aim(0.95, 11.0);
  // Point-to-line distance from the keeper to the path (0, 8) -> (0.95, 11): |cross| / |d|.
  const V2 d = aim - in.poi, r = in.keeper - in.poi;
  const double dist = std::abs(d.x() * r.y() - d.y() * r.x()) / d.norm();
  EXPECT_NEAR(keeper_margin(in, aim), dist - in.reach, 1e-3);
}

TEST(KeeperAim, KeeperAtTheLeftPostAimsAtTheRightHalf) {
  KeeperAimInput in = input();
  in.keeper = V2(-1.0, 10.6);
  const KeeperAim a = keeper_aim(in, V2(0.0, 11.0), 0.0);
  ASSERT_TRUE(a.found);
  EXPECT_GT(a.aim.x(), 0.0);
  // The farthest candidate from a keeper on the left: the right end of the aimed range.
  EXPECT_NEAR(a.aim.x(), 1.2 - 0.25, 1e-12);
  EXPECT_NEAR(a.aim.y(), 11.0, 1e-12);
  // Mirrored: the left half.
  in.keeper = V2(1.0, 10.6);
  EXPECT_NEAR(keeper_aim(in, V2(0.0, 11.0), 0.0).aim.x(), -(1.2 - 0.25), 1e-12);
}

TEST(KeeperAim, KeeperInTheMiddleMovingLeftIsAnticipated) {
  KeeperAimInput in = input();
  in.keeper = V2(0.0, 10.6);
  in.keeper_vel = V2(-1.0, 0.0);  // at the push 0.4 m to the left
  EXPECT_NEAR(keeper_at_push(in).x(), -0.4, 1e-12);
  const KeeperAim left = keeper_aim(in, V2(0.0, 11.0), 0.0);
  EXPECT_GT(left.aim.x(), 0.0);
  in.keeper_vel = V2(1.0, 0.0);
  EXPECT_LT(keeper_aim(in, V2(0.0, 11.0), 0.0).aim.x(), 0.0);
  // Far beyond the post the keeper stays in the goal mouth.
  in.keeper_vel = V2(10.0, 0.0);
  EXPECT_NEAR(keeper_at_push(in).x(), 1.2, 1e-12);
}

TEST(KeeperAim, BlockedLanesAreNotAimedAt) {
  KeeperAimInput in = input();
  in.keeper = V2(-1.0, 10.6);
  // A defender on the way to the right half: every point right of x = 0.2 is blocked.
  const std::vector<strategy::Circle> defender{{V2(0.55, 9.5), 0.3}};
  in.blockers = defender;
  const KeeperAim a = keeper_aim(in, V2(0.0, 11.0), 0.0);
  ASSERT_TRUE(a.found);
  EXPECT_TRUE(lane_free(in.poi, a.aim, defender, in.ball_radius));
  EXPECT_LT(a.aim.x(), 0.95);
  // Every lane blocked: nothing found.
  const std::vector<strategy::Circle> wall{{V2(0.0, 9.0), 1.5}};
  in.blockers = wall;
  EXPECT_FALSE(keeper_aim(in, V2(0.0, 11.0), 0.0).found);
}

TEST(KeeperAim, TheKeptAimStaysWithinTheHysteresis) {
  KeeperAimInput in = input();
  in.keeper =
      V2(-0.05, 10.6);  // nearly central: the right end is only a little better than the left
  const V2 left(-(1.2 - 0.25), 11.0);
  const KeeperAim free = keeper_aim(in, left, 0.0);
  EXPECT_GT(free.aim.x(), 0.0);
  const double gain = free.margin - keeper_margin(in, left);
  ASSERT_GT(gain, 0.0);
  EXPECT_EQ(keeper_aim(in, left, gain + 0.01).aim, left);
  EXPECT_EQ(keeper_aim(in, left, gain - 0.01).aim, free.aim);
}
