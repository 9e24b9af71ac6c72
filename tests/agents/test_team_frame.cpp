#include <gtest/gtest.h>

#include <numbers>

#include "agents/team_frame.h"
#include "test_random.h"

using namespace mslsim;
using namespace mslsim::agents;

TEST(TeamFrame, HomeIsTheGlobalFrame) {
  const TeamFrame f(Team::Home);
  const V2 p = f.point(Vec2{1.5, -2.0});
  EXPECT_DOUBLE_EQ(p.x(), 1.5);
  EXPECT_DOUBLE_EQ(p.y(), -2.0);
  EXPECT_DOUBLE_EQ(f.heading(0.3), 0.3);
}

TEST(TeamFrame, AwayAttacksPlusYInItsOwnFrame) {
  const TeamFrame f(Team::Away);
  // The away team attacks the home goal at global y = -11: in its frame that is +11.
  const V2 home_goal = f.point(Vec2{0.0, -11.0});
  EXPECT_DOUBLE_EQ(home_goal.y(), 11.0);
  // A robot facing the home goal (global heading -pi/2) faces +y (pi/2) in the away frame.
  EXPECT_NEAR(f.heading(-std::numbers::pi / 2), std::numbers::pi / 2, 1e-12);
  // Left/right swap: global +x is the away team's -x.
  EXPECT_DOUBLE_EQ(f.point(Vec2{2.0, 0.0}).x(), -2.0);
}

TEST(TeamFrame, RoundTripsForBothTeams) {
  test::Noise n(11);
  for (Team team : {Team::Home, Team::Away}) {
    const TeamFrame f(team);
    for (int i = 0; i < 1000; ++i) {
      const Vec2 g{n.uniform(-12, 12), n.uniform(-8, 8)};
      const double th = n.uniform(-4, 4);
      const Vec2 back = f.to_global(f.point(g));
      EXPECT_NEAR(back.x, g.x, 1e-12);
      EXPECT_NEAR(back.y, g.y, 1e-12);
      EXPECT_NEAR(wrap_angle(f.heading_to_global(f.heading(th)) - th), 0.0, 1e-12);
    }
  }
}

TEST(TeamFrame, RobotFrameConversionMatchesTheHeading) {
  // A robot facing +y that should move +y in the world drives forward (robot x).
  const V2 v = to_robot_frame(V2(0.0, 2.0), std::numbers::pi / 2);
  EXPECT_NEAR(v.x(), 2.0, 1e-12);
  EXPECT_NEAR(v.y(), 0.0, 1e-12);
  // Facing +x, moving +y is to its left (robot +y).
  const V2 w = to_robot_frame(V2(0.0, 1.0), 0.0);
  EXPECT_NEAR(w.y(), 1.0, 1e-12);
  test::Noise n(3);
  for (int i = 0; i < 1000; ++i) {
    const V2 g(n.uniform(-5, 5), n.uniform(-5, 5));
    const double th = n.uniform(-4, 4);
    EXPECT_NEAR((from_robot_frame(to_robot_frame(g, th), th) - g).norm(), 0.0, 1e-12);
    EXPECT_NEAR(to_robot_frame(g, th).norm(), g.norm(), 1e-12);
  }
}

TEST(TeamFrame, WrapAngle) {
  EXPECT_NEAR(wrap_angle(3 * std::numbers::pi), std::numbers::pi, 1e-12);
  EXPECT_NEAR(wrap_angle(-std::numbers::pi), std::numbers::pi, 1e-12);
  EXPECT_NEAR(wrap_angle(0.5 + 4 * std::numbers::pi), 0.5, 1e-12);
}
