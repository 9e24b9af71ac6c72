// World::robot_clearance: the gap between a robot's housing at a trial pose and every other
// robot's housing, against the outline's own geometry (kHousingOutline) and Box2D's polygon
// skin (b2_polygonRadius = 0.01 m per body, which the bodies keep between them).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>

#include "engine_test_support.h"

namespace mslsim::engine::testing {
namespace {

constexpr double kSkin = 2 * 0.01;  // two polygon skins
constexpr double kFloatTol = 2e-5;  // Box2D's float geometry

double outline_max_y() {
  double m = 0.0;
  for (const Vec2& v : kHousingOutline) m = std::max(m, std::abs(v.y));
  return m;
}

TEST(RobotClearance, NoOtherRobotLeavesInfiniteRoom) {
  World w(quiet_params(), 1);
  clear_robots(w);
  add_robot(w, Team::Home, 2, {0.0, 0.0, 0.0});
  EXPECT_EQ(w.robot_clearance(Team::Home, 2, {1.0, 1.0, 0.0}),
            std::numeric_limits<double>::infinity());
}

TEST(RobotClearance, SideBySideTheGapIsTheDistanceLessTheWidthAndSkins) {
  World w(quiet_params(), 1);
  clear_robots(w);
  add_robot(w, Team::Home, 2, {0.0, 0.0, 0.0});
  add_robot(w, Team::Away, 3, {3.0, 3.0, 0.0});
  const double width = 2.0 * outline_max_y();  // 0.518 m: the widest points at x = 0.074
  for (double d : {0.6, 0.75, 1.3}) {
    // Both facing +x, the trial robot d to the left of robot 2.
    EXPECT_NEAR(w.robot_clearance(Team::Away, 3, {0.0, d, 0.0}), d - width - kSkin, kFloatTol) << d;
  }
  // Mouth to mouth along x: the front faces (x = 0.258) of both.
  EXPECT_NEAR(w.robot_clearance(Team::Away, 3, {0.8, 0.0, std::numbers::pi}),
              0.8 - 2 * 0.258 - kSkin, kFloatTol);
}

TEST(RobotClearance, OverlappingHousingsHaveNoGapAndItsOwnPlaceDoesNotCount) {
  World w(quiet_params(), 1);
  clear_robots(w);
  add_robot(w, Team::Home, 2, {0.0, 0.0, 0.0});
  add_robot(w, Team::Home, 3, {2.0, 0.0, 0.0});
  EXPECT_LE(w.robot_clearance(Team::Home, 3, {0.3, 0.0, 0.0}), 0.0);
  // Robot 2 at its own place: only robot 3 counts, 2 m away.
  EXPECT_GT(w.robot_clearance(Team::Home, 2, {0.0, 0.0, 0.0}), 1.0);
  // An inactive robot is off the field.
  w.set_robot_active(Team::Home, 2, false);
  EXPECT_EQ(w.robot_clearance(Team::Home, 3, {0.3, 0.0, 0.0}),
            std::numeric_limits<double>::infinity());
  EXPECT_THROW((void)w.robot_clearance(Team::Home, 3, {std::nan(""), 0.0, 0.0}),
               std::invalid_argument);
}

// Any two poses: the gap lies between the centre distance less two circumradii and less two
// inradii (the housing is convex, so it contains its incircle and lies in its circumcircle).
TEST(RobotClearance, RandomPosesLieBetweenTheInAndCircumcircleBounds) {
  double circum = 0.0, in = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kHousingFaces; ++i) {
    const Vec2 a = kHousingOutline[i], b = kHousingOutline[(i + 1) % kHousingFaces];
    circum = std::max(circum, std::hypot(a.x, a.y));
    // Distance from the centre to the face's line.
    in = std::min(in, std::abs(a.x * b.y - a.y * b.x) / std::hypot(b.x - a.x, b.y - a.y));
  }
  World w(quiet_params(), 1);
  clear_robots(w);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 500; ++k) {
    const Pose other{0.0, 0.0, 3.2 * u(rng)};
    add_robot(w, Team::Away, 4, other);
    const double r = 0.8 + 0.6 * u(rng), a = 3.2 * u(rng);
    const Pose trial{r * std::cos(a), r * std::sin(a), 3.2 * u(rng)};
    const double gap = w.robot_clearance(Team::Home, 1, trial);
    EXPECT_GE(gap, std::max(0.0, r - 2 * circum - kSkin) - kFloatTol) << k;
    EXPECT_LE(gap, std::max(0.0, r - 2 * in - kSkin) + kFloatTol) << k;
  }
}

// The nearest-first cut (robots whose centre-distance bound exceeds the least gap found are not
// measured) returns the same minimum as measuring every robot: the gap to each robot alone,
// the others off the field, and the least of those, bit for bit.
TEST(RobotClearance, TheNearestFirstCutGivesTheMinimumOverEveryRobot) {
  World w(quiet_params(), 1);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 100; ++k) {
    std::array<Pose, 2 * kRobotsPerTeam> poses{};
    for (Pose& q : poses) q = {4.0 * u(rng), 6.0 * u(rng), 3.2 * u(rng)};
    const Pose trial{4.0 * u(rng), 6.0 * u(rng), 3.2 * u(rng)};
    double least = std::numeric_limits<double>::infinity();
    for (int only = 1; only < 2 * kRobotsPerTeam; ++only) {  // robot 0 (home 1) is the trial one
      clear_robots(w);
      add_robot(w, Team::Home, 1, poses[0]);
      const Team t = only < kRobotsPerTeam ? Team::Home : Team::Away;
      add_robot(w, t, only % kRobotsPerTeam + 1, poses[static_cast<std::size_t>(only)]);
      least = std::min(least, w.robot_clearance(Team::Home, 1, trial));
    }
    clear_robots(w);
    for (int i = 0; i < 2 * kRobotsPerTeam; ++i)
      add_robot(w, i < kRobotsPerTeam ? Team::Home : Team::Away, i % kRobotsPerTeam + 1,
                poses[static_cast<std::size_t>(i)]);
    EXPECT_EQ(w.robot_clearance(Team::Home, 1, trial), least) << k;
  }
}

}  // namespace
}  // namespace mslsim::engine::testing
