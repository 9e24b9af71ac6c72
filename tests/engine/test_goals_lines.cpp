// Goals, nets and lines: the net keeps the ball, posts bounce it, the crossbar lets a high
// ball over, and the whole ball over a line is a LineCrossed event with its height.
#include <gtest/gtest.h>

#include "engine_test_support.h"

namespace mslsim::engine::testing {
namespace {

struct Outcome {
  double max_y = -1e9;
  int goals = 0;
  int goal_lines = 0;
  int touch_lines = 0;
  Event first_line;
};

Outcome roll(World& w, int steps) {
  Outcome o;
  for (int k = 0; k < steps; ++k) {
    w.step();
    o.max_y = std::max(o.max_y, w.state().ball.y);
    for (const Event& e : w.events()) {
      if (e.kind == EventKind::GoalEntered) ++o.goals;
      if (e.kind == EventKind::LineCrossed) {
        if (o.goal_lines + o.touch_lines == 0) o.first_line = e;
        (e.line == Line::Goal ? o.goal_lines : o.touch_lines)++;
      }
    }
  }
  return o;
}

TEST(Goals, TheNetKeepsTheBall) {
  for (const FieldGeometry& f : {kFieldMsl2024, kFieldMsl2016}) {
    EngineParams p = quiet_params();
    p.field = f;
    World w(p, 1);
    clear_robots(w);
    w.place_ball(0.3, f.half_length() - 2.0, 0.0, 0.0, 4.0);
    const Outcome o = roll(w, static_cast<int>(4.0 / p.dt));
    EXPECT_EQ(o.goals, 1) << f.preset;
    EXPECT_EQ(o.goal_lines, 1) << f.preset;
    EXPECT_GT(o.first_line.y, 0.0);
    EXPECT_TRUE(w.state().ball.in_goal);
    EXPECT_GT(w.state().ball.y - p.ball.radius, f.half_length());
    EXPECT_LT(w.state().ball.y, f.half_length() + f.goal_depth);
    EXPECT_EQ(ball_speed(w), 0.0);
    // Placing the ball again frees it.
    w.place_ball(0.0, 0.0, 0.0, 1.0, 0.0);
    EXPECT_FALSE(w.state().ball.in_goal);
    w.step();
    EXPECT_GT(ball_speed(w), 0.9);
  }
}

TEST(Goals, HomeGoalAndTheGoalLineEventsOfBothEnds) {
  EngineParams p = quiet_params();
  World w(p, 1);
  clear_robots(w);
  w.place_ball(-0.5, -p.field.half_length() + 1.0, 0.0, 0.0, -3.0);
  const Outcome o = roll(w, 1000);
  EXPECT_EQ(o.goals, 1);
  EXPECT_LT(o.first_line.y, -p.field.half_length());
}

TEST(Goals, APostBouncesTheBallBack) {
  EngineParams p = quiet_params();
  World w(p, 1);
  clear_robots(w);
  const double post_x = 0.5 * p.field.goal_width + p.field.goal_post_radius;
  w.place_ball(post_x, p.field.half_length() - 2.0, 0.0, 0.0, 3.0);
  const Outcome o = roll(w, 1500);
  EXPECT_EQ(o.goals, 0);
  EXPECT_LT(w.state().ball.y, p.field.half_length());
}

TEST(Goals, WideOfTheGoalIsOutOverTheGoalLine) {
  EngineParams p = quiet_params();
  World w(p, 1);
  clear_robots(w);
  w.place_ball(3.0, p.field.half_length() - 1.0, 0.0, 0.0, 2.0);
  const Outcome o = roll(w, 1500);
  EXPECT_EQ(o.goals, 0);
  EXPECT_EQ(o.goal_lines, 1);
  EXPECT_EQ(o.first_line.line, Line::Goal);
  // The whole ball is over the line at the event: centre one radius beyond it, within a step.
  EXPECT_NEAR(o.first_line.y, p.field.half_length() + p.ball.radius, 2.0 * p.dt + 1e-3);
  EXPECT_EQ(o.first_line.z, 0.0);
  // The barrier at the border's edge stops it.
  EXPECT_LT(w.state().ball.y, p.field.half_length() + p.field.border);
}

TEST(Goals, AHighBallFliesOverTheCrossbarALowOneScores) {
  EngineParams p = quiet_params();
  const double g = p.ball.gravity;
  for (double z_at_line : {1.3, 0.4}) {
    World w(p, 1);
    clear_robots(w);
    // Launched 1 m before the line at 5 m/s, with vz chosen to pass the line at z_at_line
    // on the way up: z(t) = z0 + vz t - g t^2 / 2 with t = 0.2 s to the line's near side.
    const double t = (1.0 + p.ball.radius) / 5.0;
    const double z0 = 0.5, vz = (z_at_line - z0 + 0.5 * g * t * t) / t;
    w.place_ball(0.0, p.field.half_length() - 1.0, z0, 0.0, 5.0, vz);
    const Outcome o = roll(w, 1500);
    EXPECT_EQ(o.goal_lines, 1) << z_at_line;
    EXPECT_NEAR(o.first_line.z, z_at_line, 0.05) << z_at_line;
    EXPECT_EQ(o.goals, z_at_line < p.field.goal_height ? 1 : 0) << z_at_line;
    if (z_at_line > p.field.goal_height) {
      EXPECT_GT(o.max_y, p.field.half_length() + p.field.goal_depth);  // over the back net
      EXPECT_FALSE(w.state().ball.in_goal);
    }
  }
}

TEST(Lines, TouchLineCrossingWithTheBallHeight) {
  EngineParams p = quiet_params();
  World w(p, 1);
  clear_robots(w);
  w.place_ball(p.field.half_width() - 1.0, 2.0, 0.0, 2.0, 0.0);
  const Outcome o = roll(w, 1000);
  EXPECT_EQ(o.touch_lines, 1);
  EXPECT_EQ(o.first_line.line, Line::Touch);
  EXPECT_NEAR(o.first_line.x, p.field.half_width() + p.ball.radius, 2.0 * p.dt + 1e-3);
  // A ball that stays on the line (not wholly over) is not out.
  World v(p, 1);
  clear_robots(v);
  v.place_ball(p.field.half_width() - 1.0, 2.0, 0.0,
               std::sqrt(2.0 * 0.6 * (1.0 + 0.5 * p.ball.radius)), 0.0);
  EXPECT_EQ(roll(v, 2000).touch_lines, 0);
}

}  // namespace
}  // namespace mslsim::engine::testing
