// The decision-time features (agents/corner_features.h) of hand-placed corners: distances and
// angles by Pythagoras, the keeper and the nearest defender picked by hand, the side's sign,
// a pass's travel time by the constant-deceleration formula, and NaN where nothing is seen.
#include <gtest/gtest.h>

#include <cmath>

#include "agents/corner_features.h"
#include "agents/skill_rankings.h"
#include "corner_world.h"

using namespace mslsim;
using namespace mslsim::agents;
using test::World;

namespace {

CornerFeatures features_of(World& w, const V2& ball, const V2& spot) {
  w.s.self.pos = ball + V2(0.3, 0.3);
  w.s.mates[4].valid = true;
  w.s.mates[4].pos = spot;
  w.s.obstacles = w.s.opponents;
  const PushPlan push = plan_push(w.s, ball, w.s.self_id, w.s.mates[4], false);
  return corner_features({w.s, ball, spot, spot, 5, push, 0.25, 0.5, 0.75});
}

}  // namespace

TEST(CornerFeatures, TravelTimeIsTheConstantDecelerationFormula) {
  // v^2 = 25 - 2 * 1 * 8 = 9: 3 m/s on arrival after (5 - 3) / 1 = 2 s.
  EXPECT_NEAR(ball_travel_time(8.0, 5.0, -1.0), 2.0, 1e-12);
  // 2 m/s stops after 2 m, short of 5 m: the time until it stops, 2 s.
  EXPECT_NEAR(ball_travel_time(5.0, 2.0, -1.0), 2.0, 1e-12);
  EXPECT_NEAR(ball_travel_time(6.0, 3.0, 0.0), 2.0, 1e-12);  // no deceleration: d / v
  EXPECT_TRUE(std::isnan(ball_travel_time(1.0, 0.0, -1.0)));
}

TEST(CornerFeatures, TheSpotTheKeeperAndTheNearestDefender) {
  World w;
  const double hl = w.f.half_length();
  const V2 ball(w.f.half_width() - 0.25, hl - 0.25), spot(1.0, hl - 3.0);
  w.opponent(0.2, hl - 0.5);   // the keeper: nearest the goal's centre
  w.opponent(1.0, hl - 4.5);   // 1.5 m behind the spot
  w.opponent(-3.0, hl - 6.0);  // far away
  const CornerFeatures f = features_of(w, ball, spot);
  EXPECT_DOUBLE_EQ(f.receiver_x, 1.0);
  EXPECT_DOUBLE_EQ(f.receiver_lateral, 1.0);  // the corner is at +x
  EXPECT_NEAR(f.receiver_line_dist, 3.0, 1e-12);
  EXPECT_NEAR(f.receiver_goal_dist, std::sqrt(10.0), 1e-12);
  EXPECT_NEAR(f.receiver_goal_angle, std::atan2(1.0, 3.0), 1e-12);
  EXPECT_NEAR(f.pass_length, (spot - ball).norm(), 1e-12);
  EXPECT_NEAR(f.keeper_x, 0.2, 1e-12);
  EXPECT_NEAR(f.keeper_y, hl - 0.5, 1e-12);
  EXPECT_NEAR(f.defender_spot_dist, 1.5, 1e-12);
  // The defender behind the spot is 1.5 m from the pass line's end (the spot), nearer than
  // the far one is to any point of it.
  EXPECT_NEAR(f.defender_pass_line_dist, 1.5, 1e-9);
  // D_s: the POI's distance from the pusher's spot; the keeper's from the POI.
  EXPECT_NEAR(f.d_s, (V2(f.poi_x, f.poi_y) - spot).norm(), 1e-12);
  EXPECT_NEAR(f.keeper_poi_dist, (V2(f.poi_x, f.poi_y) - V2(0.2, hl - 0.5)).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(f.push_soft, 0.25);
  EXPECT_DOUBLE_EQ(f.pass_rank, 0.5);
  EXPECT_DOUBLE_EQ(f.pass_soft, 0.75);
  EXPECT_GE(f.open_goal_width, 0.0);
  EXPECT_LE(f.open_goal_width, w.f.goal_width);
  // The pass is kicked at no more than agents.kick.pass_speed_max: at least length / max.
  EXPECT_GE(f.pass_time, f.pass_length / w.p.kick.pass_speed_max - 1e-12);
}

TEST(CornerFeatures, TheLeftCornerMirrorsTheLateralOffset) {
  World w;
  const double hl = w.f.half_length();
  w.opponent(0.0, hl - 0.5);
  const CornerFeatures f =
      features_of(w, V2(-(w.f.half_width() - 0.25), hl - 0.25), V2(-1.5, hl - 2.0));
  EXPECT_DOUBLE_EQ(f.receiver_lateral, 1.5);
  // Only the keeper is seen: no field defender to measure.
  EXPECT_TRUE(std::isnan(f.defender_spot_dist));
  EXPECT_TRUE(std::isnan(f.defender_pass_line_dist));
}

TEST(CornerFeatures, NothingSeenIsNaNNotZero) {
  World w;
  const double hl = w.f.half_length();
  const CornerFeatures f =
      features_of(w, V2(w.f.half_width() - 0.25, hl - 0.25), V2(1.0, hl - 3.0));
  EXPECT_TRUE(std::isnan(f.keeper_x));
  EXPECT_TRUE(std::isnan(f.keeper_poi_dist));
  // With no blocker at all the whole aimable mouth is open from the POI.
  EXPECT_NEAR(f.open_goal_width,
              w.f.goal_width - 2.0 * (w.f.goal_post_radius + w.p.robot.ball_radius), 1e-9);
}

TEST(CornerFeatures, EveryFieldHasAUniqueNameAndAUnit) {
  const auto fields = corner_feature_fields();
  EXPECT_GE(fields.size(), 30u);
  for (std::size_t i = 0; i < fields.size(); ++i) {
    EXPECT_GT(std::string(fields[i].unit).size(), 0u);
    for (std::size_t j = i + 1; j < fields.size(); ++j)
      EXPECT_NE(std::string(fields[i].name), fields[j].name);
  }
}
