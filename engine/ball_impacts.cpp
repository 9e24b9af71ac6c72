// Ball-housing impacts (docs/design.md §3: rigid-body restitution at the contact point, the thesis'
// e_n [§3.3.2.3]), applied by the engine itself since the ball never meets a robot inside Box2D;
// and the ball pushed out of a housing kept out of the nets, posts and barrier it was pushed into.
#include <algorithm>

#include "engine/housing_contact.h"
#include "engine/world_impl.h"

namespace mslsim::engine {

bool World::Impl::impact_with(int i) {
  const double r_ball = p.ball.radius;
  const double theta = robot_theta(i);
  const Vec2 pos = robot_pos(i);
  const auto contact = housing_contact(rotate(ball_pos() - pos, -theta), r_ball);
  if (!contact) return false;
  const Vec2 n = rotate(contact->normal, theta);
  const Vec2 cp = pos + rotate(contact->point, theta);
  const Vec2 v_s = point_velocity(i, cp);
  const Vec2 v_b = ball_vel();
  const Vec2 u = v_b - v_s;
  const double u_n = dot(u, n);
  Vec2 v_after = v_b;
  if (u_n < 0.0) {  // approaching: one impact per approach
    double e_n = p.impact.e_n, e_t = p.impact.e_t;
    if (p.impact.noise > 0.0) {
      e_n = std::clamp(e_n + p.impact.noise * impact_rng.normal(), 0.0, 1.0);
      e_t = std::clamp(e_t + p.impact.noise * impact_rng.normal(), 0.0, 1.0);
    }
    const Vec2 u_t = u - u_n * n;
    v_after = v_s + (-e_n * u_n) * n + e_t * u_t;
    const TouchHow how = dot(v_s, n) >= p.impact.push_speed ? TouchHow::Push : TouchHow::Bounce;
    Event impact = robot_event(EventKind::Impact, i);
    impact.how = how;
    impact.v_before = v_b;
    impact.v_after = v_after;
    impact.v_surface = v_s;
    impact.normal = n;
    impact.face = contact->face;
    push_event(impact);
    Event touch = robot_event(EventKind::Touch, i);
    touch.how = how;
    touch.face = contact->face;
    push_event(touch);
  }
  // Never leave the ball inside the housing: out along the normal.
  set_ball(cp + (r_ball + kSeparation) * n, v_after);
  if (p.ball.model == BallModel::ConstantDeceleration) planar.roll = v_after;
  return u_n < 0.0;
}

// A ball pushed out of a housing against the barrier would be pushed through it (Box2D's
// chain is one-sided): keep it inside, bouncing off as Box2D would.
void World::Impl::keep_inside_barrier() {
  const double lim_x = p.field.half_width() + p.field.border - p.ball.radius;
  const double lim_y = p.field.half_length() + p.field.border - p.ball.radius;
  Vec2 pos = ball_pos(), v = ball_vel();
  bool moved = false;
  auto clamp_axis = [&](double& x, double& vx, double lim) {
    if (std::abs(x) <= lim) return;
    const double side = x > 0.0 ? 1.0 : -1.0;
    x = side * lim;
    if (vx * side > 0.0) vx = -p.ball.wall_restitution * vx;
    moved = true;
  };
  clamp_axis(pos.x, v.x, lim_x);
  clamp_axis(pos.y, v.y, lim_y);
  if (moved) set_ball(pos, v);
}

// Likewise a ball squeezed between a housing and a net or post must not be pushed through
// it (into the goal from outside, or out of it): back to the side it came from, touching.
void World::Impl::keep_outside_nets(Vec2 before) {
  if (vertical.z > p.field.goal_height) return;  // above the nets
  Vec2 pos = ball_pos(), v = ball_vel();
  bool moved = false;
  for (const Segment& net : nets) {
    const Vec2 d = net.b - net.a;
    const double len = norm(d);
    const Vec2 nrm{-d.y / len, d.x / len};
    const double s0 = dot(before - net.a, nrm), s1 = dot(pos - net.a, nrm);
    if (s0 == 0.0 || s0 * s1 > 0.0) continue;  // still on its side
    const Vec2 x = before + (s0 / (s0 - s1)) * (pos - before);
    const double u = dot(x - net.a, d) / (len * len);
    if (u < 0.0 || u > 1.0) continue;  // passed beside the net, not through it
    const double side = s0 > 0.0 ? 1.0 : -1.0;
    pos = pos + (side * p.ball.radius - s1) * nrm;
    const double vn = dot(v, nrm);
    if (vn * side < 0.0) v = v - ((1.0 + p.ball.wall_restitution) * vn) * nrm;
    moved = true;
  }
  // A post: out on the side the ball came from.
  const double reach = p.field.goal_post_radius + p.ball.radius;
  for (const Vec2& post : posts) {
    const Vec2 off = pos - post;
    if (dot(off, off) >= reach * reach) continue;
    Vec2 from = before - post;
    const double len = norm(from);
    if (len == 0.0) continue;
    from = (1.0 / len) * from;
    pos = post + (reach + kSeparation) * from;
    const double vn = dot(v, from);
    if (vn < 0.0) v = v - ((1.0 + p.ball.wall_restitution) * vn) * from;
    moved = true;
  }
  if (moved) set_ball(pos, v);
}

void World::Impl::impacts() {
  if (in_goal || vertical.z > p.robot.height) return;  // a lob flies over the robots
  const Vec2 before = ball_pos();
  for (int i = 0; i < kRobotCount; ++i) {
    if (!robots[i].active) continue;
    if (holder == i) continue;
    if (surely_apart(i)) continue;  // no contact: the exact tests below would find none
    if (holder >= 0) {
      // Another housing reaching a held ball knocks it out of the handler.
      const auto c =
          housing_contact(rotate(ball_pos() - robot_pos(i), -robot_theta(i)), p.ball.radius);
      if (!c) continue;
      release(holder);
    }
    impact_with(i);
  }
  keep_outside_nets(before);
  keep_inside_barrier();
}

}  // namespace mslsim::engine
