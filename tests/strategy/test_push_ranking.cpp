// Push ranking (§3.3.1.2): (3.2), the obstacle trapezium, every hard condition on a situation
// that violates only it, the partials by hand, and the POI picked on the line mu-field.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "strategy/strategy.h"

namespace mslsim::strategy {
namespace {

TEST(PartialRanking, Equation32) {
  const PartialRankingParams p{0.5, 2.0};
  EXPECT_DOUBLE_EQ(partial_ranking(1.0, p), 0.25);
  EXPECT_DOUBLE_EQ(partial_ranking(0.0, p), 0.5);
  EXPECT_DOUBLE_EQ(partial_ranking(-1.0, p), 0.5);  // capped at lambda_max
  EXPECT_DOUBLE_EQ(partial_ranking(3.0, p), 0.0);   // never negative
}

TEST(Trapezium, WidthGrowsWithDistance) {
  const Trapezium t{0.2, 0.1};
  const Vec2 a(0, 0), b(10, 0);
  const Circle edge{Vec2(5, 0.75), 0.05};  // half-width 0.2 + 0.1 * 5 = 0.7 at x = 5
  EXPECT_FALSE(trapezium_free(a, b, t, std::span<const Circle>(&edge, 1)));
  const Circle outside{Vec2(5, 0.76), 0.05};
  EXPECT_TRUE(trapezium_free(a, b, t, std::span<const Circle>(&outside, 1)));
  const Circle near_start{Vec2(1, 0.3), 0.05};  // 0.2 + 0.1 + 0.05 = 0.35 >= 0.3
  EXPECT_FALSE(trapezium_free(a, b, t, std::span<const Circle>(&near_start, 1)));
  const Circle behind{Vec2(-0.5, 0), 0.1};
  EXPECT_TRUE(trapezium_free(a, b, t, std::span<const Circle>(&behind, 1)));
  EXPECT_NEAR(expansion_from_accuracy(0.14, 3.0), 0.14 / 3.0, 1e-15);
}

// A corner push that passes every hard condition: shooter in the right corner, pusher in
// front of the goal (goal line y = 9), POI 1 m in front of the pusher towards the goal centre.
PushSituation base() {
  PushSituation s;
  s.shooter = Vec2(5.5, 8.5);
  s.ball = Vec2(5.3, 8.4);
  s.pusher.pos = Vec2(0, 6);
  s.pusher.heading = 0.0;
  s.target = Vec2(0, 9);
  s.poi = Vec2(0, 7);
  s.obstacles = {Circle{Vec2(-4, 2), 0.26}};
  s.goal_line_y = 9.0;
  return s;
}

TEST(PushRanking, BaseSituationPasses) {
  const PushRanking r = push_ranking(base(), PushRankingParams{});
  EXPECT_EQ(r.failed, PushHardCondition::None);
  EXPECT_GT(r.value, 0.0);
}

void expect_only(const PushSituation& s, PushHardCondition c) {
  const PushRanking r = push_ranking(s, PushRankingParams{});
  EXPECT_EQ(r.failed, c) << to_string(r.failed) << " instead of " << to_string(c);
  EXPECT_EQ(r.value, 0.0);
}

TEST(PushRanking, EachHardConditionAlone) {
  PushSituation s = base();
  s.obstacles.push_back(Circle{Vec2(2.65, 7.7), 0.25});  // on the ball's way to the POI
  expect_only(s, PushHardCondition::BallPathBlocked);

  s = base();
  s.obstacles.push_back(Circle{Vec2(0, 8.5), 0.25});  // between POI and target
  expect_only(s, PushHardCondition::PushedPathBlocked);

  s = base();
  // 0.38 m beside the pusher's way: inside its 0.3 + 0.1 body corridor, outside the ball's
  // 0.15 + 0.05 * 0.5 + 0.1 trapezium.
  s.obstacles.push_back(Circle{Vec2(0.38, 6.5), 0.1});
  expect_only(s, PushHardCondition::PusherPathBlocked);

  s = base();
  s.poi = Vec2(0, -0.5);
  expect_only(s, PushHardCondition::PoiInOwnHalf);

  s = base();
  s.pusher.pos = Vec2(5.5, 6);  // 3 m from the goal line the zone is 3.5 m either side
  s.poi = Vec2(2.75, 7.5);
  expect_only(s, PushHardCondition::PusherOutsideZone);

  s = base();
  s.shooter = Vec2(1.0, 6.2);
  s.ball = Vec2(1.0, 6.3);
  expect_only(s, PushHardCondition::ShooterTooClose);
  s.ball_shot = true;  // only before the shot
  EXPECT_EQ(push_ranking(s, PushRankingParams{}).failed, PushHardCondition::None);

  s = base();
  s.pusher_vel = Vec2(1.0, 0.0);
  expect_only(s, PushHardCondition::PusherTooFast);
  s.ball_shot = true;
  EXPECT_EQ(push_ranking(s, PushRankingParams{}).failed, PushHardCondition::None);
}

TEST(PushRanking, PartialsHandWorked) {
  PushRankingParams p;
  p.coeffs = {0.7, 0.7};  // mirror law: the surface normal bisects -v1 and v2
  PushSituation s = base();
  const double in = std::atan2(1.4, 5.3);  // direction of -v1 = ball - POI
  const double normal = 0.5 * (in + std::numbers::pi / 2);
  s.pusher.heading = normal;  // the centre surface faces +x of the robot
  const PushRanking r = push_ranking(s, p);
  ASSERT_EQ(r.failed, PushHardCondition::None);
  EXPECT_NEAR(r.dist, 2.0, 1e-12);
  EXPECT_NEAR(r.dist_rank, 0.4 * (1 - 2.0 / 6.0), 1e-12);
  EXPECT_NEAR(r.push_angle, std::numbers::pi / 2 - in, 1e-12);
  EXPECT_NEAR(r.push_angle_rank, 0.3 * (1 - (std::numbers::pi / 2 - in) / 2.5), 1e-12);
  EXPECT_NEAR(r.required_rotation, 0.0, 1e-9);
  EXPECT_NEAR(r.orientation_rank, 0.3, 1e-9);
  EXPECT_NEAR(r.value, r.dist_rank + r.push_angle_rank + r.orientation_rank, 1e-15);
  s.pusher.heading = normal - 0.5;
  EXPECT_NEAR(push_ranking(s, p).required_rotation, 0.5, 1e-9);
}

TEST(PushRanking, PoiFromTheLineMuField) {
  PushSituation s = base();
  const PoiChoice c = choose_poi(s, PushRankingParams{}, 30);
  ASSERT_TRUE(c.found);
  EXPECT_NEAR(c.poi.x(), 0.0, 1e-12);  // on the line pusher -> target
  EXPECT_GT(c.poi.y(), 6.0);
  EXPECT_LT(c.poi.y(), 9.0);
  EXPECT_DOUBLE_EQ(c.ranking.value, *std::max_element(c.values.begin(), c.values.end()));
  s.obstacles.push_back(Circle{Vec2(0, 8.9), 0.3});  // blocks every pushed path
  EXPECT_FALSE(choose_poi(s, PushRankingParams{}, 30).found);
}

// The required rotation (§3.3.1.2, orientation partial) is the least turn of the pusher to any
// push surface's pose at the POI (3.28): the same double as taking pose_for_push per surface.
TEST(PushRanking, RequiredRotationIsTheLeastTurnToAnySurfacePose) {
  std::mt19937_64 rng(3);
  auto uniform = [&](double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
  };
  std::vector<PushSurface> surfaces;
  for (int k = 0; k < 6; ++k)
    surfaces.push_back({Vec2(uniform(-0.3, 0.3), uniform(-0.3, 0.3)),
                        uniform(-std::numbers::pi, std::numbers::pi)});
  const PushRankingParams params;
  for (int k = 0; k < 2000; ++k) {
    PushSituation s = base();
    s.ball = Vec2(uniform(-6, 6), uniform(0, 9));
    s.poi = Vec2(uniform(-3, 3), uniform(4, 8.5));
    s.target = Vec2(uniform(-1, 1), 9.0);
    s.pusher.heading = uniform(-7, 7);
    s.surfaces = k % 5 == 0 ? std::vector<PushSurface>{} : surfaces;
    const PushRanking r = push_ranking(s, params);
    const PushSolution sol = solve_static_push(s.poi - s.ball, s.target - s.poi, params.coeffs);
    const std::vector<PushSurface> used =
        s.surfaces.empty() ? std::vector<PushSurface>{PushSurface{}} : s.surfaces;
    double least = std::numeric_limits<double>::infinity();
    for (const PushSurface& f : used)
      least = std::min(
          least, std::abs(wrap_angle(pose_for_push(s.poi, sol.phi_s, f, s.ball_radius).heading -
                                     s.pusher.heading)));
    ASSERT_EQ(r.required_rotation, least) << "case " << k;
    EXPECT_LE(r.required_rotation, std::numbers::pi);
  }
}

}  // namespace
}  // namespace mslsim::strategy
