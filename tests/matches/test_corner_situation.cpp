// The corner situation (matches/corners/corner_situation.h): a function of (seed, episode) and the
// corner.* keys, inside their ranges, with the taker behind the ball at its configured distance.
#include <gtest/gtest.h>

#include <cmath>

#include "messages/field_geometry.h"
#include "matches/corners/corner_situation.h"

namespace mslsim {
namespace {

TEST(CornerSituation, DependsOnSeedAndEpisodeOnly) {
  const Config c = Config::defaults();
  const CornerSituation a = corner_situation(c, 5, 3), b = corner_situation(c, 5, 3);
  EXPECT_EQ(a.receiver_dist, b.receiver_dist);
  EXPECT_EQ(a.home_start[4].x, b.home_start[4].x);
  const CornerSituation other = corner_situation(c, 5, 4);
  EXPECT_NE(a.receiver_dist, other.receiver_dist);
  const CornerSituation other_seed = corner_situation(c, 6, 3);
  EXPECT_NE(a.receiver_dist, other_seed.receiver_dist);
  for (int k = 0; k < 200; ++k) {
    const CornerSituation s = corner_situation(c, 9, k);
    EXPECT_EQ(s.episode, k);
    EXPECT_GE(s.receiver_dist, c.number("corner.receiver_dist_min"));
    EXPECT_LE(s.receiver_dist, c.number("corner.receiver_dist_max"));
    EXPECT_LE(std::abs(s.receiver_x), c.number("corner.receiver_x_max"));
    EXPECT_TRUE(s.corner_x_sign == 1.0 || s.corner_x_sign == -1.0);
  }
}

// Both corners come up (a fair coin over 400 episodes: 200 +- 4 sigma = 40), and every robot
// starts within corner.start_jitter of its spot: home in its half behind the attack, the away
// keeper on its line.
TEST(CornerSituation, BothCornersAndTheStartsWithinTheirJitter) {
  const Config c = Config::defaults();
  const FieldGeometry field = *field_preset(c.text("field.preset"));
  const double hl = field.half_length(), j = c.number("corner.start_jitter");
  int right = 0;
  for (int k = 0; k < 400; ++k) {
    const CornerSituation s = corner_situation(c, 2, k);
    right += s.corner_x_sign > 0;
    EXPECT_DOUBLE_EQ(s.home_start[0].y, -hl + 0.6);  // the keepers are not jittered
    EXPECT_DOUBLE_EQ(s.away_start[0].y, hl - 0.6);
    EXPECT_LE(std::abs(s.home_start[1].x + 2.0), j);
    EXPECT_LE(std::abs(s.home_start[1].y + 2.0), j);
    // The pusher / receiver starts a metre before its spot, within the jitter.
    EXPECT_LE(std::abs(s.home_start[4].y - (hl - s.receiver_dist - 1.0)), j);
  }
  EXPECT_NEAR(right, 200, 40);
}

// The taker starts corner.taker_start_dist from the corner ball, facing it; the ball is
// referee.corner_ball_inset from both the touch line and the goal line of the situation's corner.
TEST(CornerSituation, TheTakerFacesTheBallAtItsDistance) {
  Config c = Config::defaults();
  c.set("corner.taker_start_dist=1.5");
  const FieldGeometry field = *field_preset(c.text("field.preset"));
  for (int k = 0; k < 50; ++k) {
    const CornerSituation s = corner_situation(c, 3, k);
    const Pose& t = s.home_start[3];
    const double inset = c.number("referee.corner_ball_inset");
    const double bx = t.x + 1.5 * std::cos(t.theta), by = t.y + 1.5 * std::sin(t.theta);
    EXPECT_NEAR(bx, s.corner_x_sign * (field.half_width() - inset), 1e-9) << k;
    EXPECT_NEAR(by, field.half_length() - inset, 1e-9) << k;
  }
}

}  // namespace
}  // namespace mslsim
