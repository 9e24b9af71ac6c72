// The ball handler and the kicker [§2.1.4]: a ball arriving slowly in the mouth is captured and
// held at the mouth while the robot stays within its with-ball limits; a kick sends it off with
// the commanded speed (and lob angle) on top of the robot's own motion.
#include <algorithm>
#include <cmath>

#include "engine/drive_limits.h"
#include "engine/world_impl.h"

namespace mslsim::engine {

void World::Impl::hold_at_mouth(int i) {
  const Vec2 centre = to_world(i, {kMouth.x + p.ball.radius - p.robot.handler_depth, 0.0});
  const Vec2 v = point_velocity(i, centre);
  set_ball(centre, v);
  planar = {v, v};  // the handler wheels roll the ball in its natural direction
  vertical = {};
}

// The ball leaves the mouth: just outside the front face, moving with the front face.
Vec2 World::Impl::release_to_front(int i) {
  const Vec2 centre = to_world(i, {kMouth.x + p.ball.radius + kSeparation, 0.0});
  const Vec2 v = point_velocity(i, centre);
  set_ball(centre, v);
  planar = {v, v};
  vertical = {};
  holder = -1;
  robots[i].in_zone = true;  // no new capture until the ball has left the zone
  return v;
}

void World::Impl::release(int i) {
  release_to_front(i);
  push_event(robot_event(EventKind::Release, i));
}

// The holder keeps the ball while the handler is on and the motion within its limits.
void World::Impl::keep_or_release_held_ball() {
  if (holder < 0) return;
  const int h = holder;
  if (!robots[h].cmd.handler_on ||
      !within_ball_limits(robot_motion(h), robot_theta(h), p.robot, norm(kMouth)))
    release(h);
  else
    hold_at_mouth(h);
}

// Kicks: an armed kicker fires once the ball is in the mouth or within reach.
void World::Impl::fire_kickers() {
  for (int i = 0; i < kRobotCount; ++i) {
    RobotSlot& r = robots[i];
    if (!r.active) continue;
    if (r.kicked_in_zone && !in_capture_zone(i)) r.kicked_in_zone = false;
    if (!r.kick_armed || in_goal) continue;
    // A ball this robot has kicked must leave the zone first (a kick re-armed every tick
    // fires once per ball); a ball that merely waits in reach (a capture declined, the
    // handler off) is kicked when the kicker fires, as a real kicker would.
    if (holder == i || (holder < 0 && !r.kicked_in_zone && in_capture_zone(i))) {
      kick(i);
      r.kick_armed = false;
    }
  }
}

void World::Impl::kick(int i) {
  const RobotSlot& r = robots[i];
  const bool was_held = holder == i;
  const Vec2 spin = planar.roll;
  double speed = std::clamp(std::isfinite(r.cmd.kick_speed) ? r.cmd.kick_speed : 0.0, 0.0,
                            p.robot.max_kick_speed);
  double angle = std::isfinite(r.cmd.kick_lob_angle) ? r.cmd.kick_lob_angle : 0.0;
  if (angle > 0.0) {
    angle = std::clamp(angle, p.robot.min_lob_angle, p.robot.max_lob_angle);
    speed = std::min(speed, p.robot.max_lob_speed);
  } else {
    angle = 0.0;
  }
  // The kicker's spread (robot.kick_*_noise): drawn only when configured, from its own stream,
  // so that an exact kicker leaves every other stream's draws as they were.
  double spread = 0.0;
  if (p.robot.kick_speed_noise > 0.0)
    speed = std::max(0.0, speed * (1.0 + p.robot.kick_speed_noise * kick_rng.normal()));
  if (p.robot.kick_angle_noise > 0.0) spread = p.robot.kick_angle_noise * kick_rng.normal();
  const Vec2 heading = rotate({1.0, 0.0}, robot_theta(i) + spread);
  Vec2 v;
  if (was_held) {
    v = release_to_front(i);
  } else {
    v = point_velocity(i, ball_pos());
    robots[i].in_zone = true;
  }
  robots[i].kicked_in_zone = true;
  v = v + (speed * std::cos(angle)) * heading;
  set_ball_velocity(v);
  // A held ball leaves with the handler's roll; a ball kicked from reach keeps its own spin.
  planar.roll = was_held ? planar.roll : spin;
  if (p.ball.model == BallModel::ConstantDeceleration) planar.roll = v;
  vertical = {0.0, speed * std::sin(angle)};
  holder = -1;
  Event e = robot_event(EventKind::Touch, i);
  e.how = TouchHow::Kick;
  push_event(e);
}

// One capture decision per approach: taken when the ball is in the zone with the handler on
// and the robot within the with-ball limits (a handler switched on, or a robot slowing down,
// while the ball waits in the zone still gets its decision); after a kick, a release or a
// failed decision, the ball must leave the zone first.
void World::Impl::try_capture() {
  bool captured = false;
  for (int i = 0; i < kRobotCount; ++i) {
    RobotSlot& r = robots[i];
    if (!r.active) continue;
    if (captured) continue;  // the ball is in another mouth now
    if (!in_capture_zone(i)) {
      r.in_zone = false;
      continue;
    }
    if (r.in_zone || !r.cmd.handler_on) continue;
    // Too fast for the handler: no decision yet (it comes once the robot has slowed down).
    if (!within_ball_limits(robot_motion(i), robot_theta(i), p.robot, norm(kMouth))) continue;
    r.in_zone = true;
    const Vec2 mouth = to_world(i, kMouth);
    const double rel = norm(ball_vel() - point_velocity(i, mouth));
    double probability = 0.0;
    if (rel <= p.robot.capture_speed_certain)
      probability = 1.0;
    else if (rel < p.robot.capture_speed_max)
      probability = (p.robot.capture_speed_max - rel) /
                    (p.robot.capture_speed_max - p.robot.capture_speed_certain);
    if (!(probability >= 1.0 || (probability > 0.0 && capture_rng.uniform() < probability)))
      continue;
    holder = i;
    captured = true;
    hold_at_mouth(i);
    Event e = robot_event(EventKind::Touch, i);
    e.how = TouchHow::Capture;
    push_event(e);
  }
}

}  // namespace mslsim::engine
