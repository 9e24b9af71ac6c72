// The ball over a line (the whole ball beyond it: LineCrossed) and into a goal (between the posts,
// under the crossbar: GoalEntered; the net then keeps it), docs/design.md §3b.
#include <cmath>

#include "engine/world_impl.h"

namespace mslsim::engine {

void World::Impl::refresh_line_flags() {
  const Vec2 b = ball_pos();
  out_goal = std::abs(b.y) - p.ball.radius > p.field.half_length();
  out_touch = std::abs(b.x) - p.ball.radius > p.field.half_width();
}

void World::Impl::lines_and_goals() {
  const Vec2 b = ball_pos();
  const FieldGeometry& f = p.field;
  const bool goal_now = std::abs(b.y) - p.ball.radius > f.half_length();
  const bool touch_now = std::abs(b.x) - p.ball.radius > f.half_width();
  const auto crossed = [&](Line line) {
    Event e;
    e.kind = EventKind::LineCrossed;
    e.line = line;
    e.z = vertical.z;
    push_event(e);
    return e;
  };
  if (touch_now && !out_touch) crossed(Line::Touch);
  if (goal_now && !out_goal) {
    const Event e = crossed(Line::Goal);
    if (!in_goal && vertical.z <= f.goal_height &&
        std::abs(b.x) < 0.5 * f.goal_width + f.goal_post_radius) {
      Event g = e;
      g.kind = EventKind::GoalEntered;
      push_event(g);
      in_goal = true;  // the net keeps the ball
      if (holder >= 0) holder = -1;
    }
  }
  out_goal = goal_now;
  out_touch = touch_now;
  if (in_goal) {
    set_ball_velocity({});
    planar = {};
    vertical = {};
  }
}

}  // namespace mslsim::engine
