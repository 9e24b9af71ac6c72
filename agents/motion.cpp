#include "agents/motion.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "agents/goal_area_rule.h"

namespace mslsim::agents {

V2 sub_target(const V2& from, const V2& to, std::span<const strategy::Circle> obstacles,
              double inflate, const MotionParams& motion) {
  const V2 d = to - from;
  const double len = d.norm();
  if (len <= 0.0) return to;
  const V2 u = d / len;
  const V2 n(-u.y(), u.x());
  double first = std::numeric_limits<double>::infinity();
  const strategy::Circle* hit = nullptr;
  // Pass just outside the inflated zone, not along its edge.
  const double widen = motion.detour_widen;
  // A target this close to a zone's edge counts as on it: neither a detour round the zone nor
  // an escape along it (both flip with the position noise and make the robot dither).
  const double edge = motion.zone_edge;
  // A squared distance this far above r^2 has a root above r whatever the rounding (relative).
  constexpr double kSurelyOutside = 1.0 + 1e-9;
  // Inside an obstacle's zone with the target outside it: go around its edge towards the
  // target, at most an eighth of a turn at a time (never through its centre).
  for (const strategy::Circle& c : obstacles) {
    const double r = c.radius + inflate;
    const V2 rel = from - c.centre;
    // Clearly outside (its norm, the root of the same squared norm, cannot round below r):
    // the test below without its square root.
    if (r >= 0.0 && rel.squaredNorm() > r * r * kSurelyOutside) continue;
    if (rel.norm() >= r || (to - c.centre).norm() < r + edge || rel.norm() <= 0.0) continue;
    const double a0 = std::atan2(rel.y(), rel.x());
    const V2 tr = to - c.centre;
    const double turn = wrap_angle(std::atan2(tr.y(), tr.x()) - a0);
    const double a = a0 + std::clamp(turn, -motion.escape_step, motion.escape_step);
    return c.centre + V2(std::cos(a), std::sin(a)) * (r * widen);
  }
  for (const strategy::Circle& c : obstacles) {
    const double r = c.radius + inflate;
    const V2 rel = c.centre - from;
    const double along = rel.dot(u);
    const double across = rel.dot(n);
    if (std::abs(across) >= r) continue;
    if (along < 0.0 || along > len + r) continue;
    // Targets inside an obstacle's zone cannot be avoided; the robot at its edge neither.
    if ((to - c.centre).norm() < r + edge || rel.norm() < r) continue;
    if (along < first) {
      first = along;
      hit = &c;
    }
  }
  if (hit == nullptr) return to;
  const double r = hit->radius + inflate;
  const V2 rel = hit->centre - from;
  const double across = rel.dot(n);
  // Pass on the side away from the obstacle's centre, a little wider than the zone.
  const double side = across > 0.0 ? -1.0 : 1.0;
  return hit->centre + n * (side * r * widen);
}

double approach_speed(double dist, double vmax, double amax, double gain) {
  if (dist <= 0.0) return 0.0;
  return std::min({vmax, std::sqrt(2.0 * amax * dist), gain * dist});
}

double turn_rate(double error, double omega_max, double alpha_max, double gain) {
  const double mag =
      std::min({omega_max, std::sqrt(2.0 * alpha_max * std::abs(error)), gain * std::abs(error)});
  return error >= 0.0 ? mag : -mag;
}

V2 clip_with_ball(const V2& v, double forward, double sideways) {
  // Each component within its limit, keeping the direction (scale the whole vector).
  double scale = 1.0;
  const double fx = v.x() > 0.0 ? forward : sideways;
  if (std::abs(v.x()) > fx) scale = std::min(scale, fx / std::abs(v.x()));
  if (std::abs(v.y()) > sideways) scale = std::min(scale, sideways / std::abs(v.y()));
  return v * scale;
}

namespace {
constexpr int kBrakePasses = 8;
constexpr double kBrakeTolerance = 1e-9;  // m/s
// Margin of the bound that leaves out limits that cannot cut (m/s, and relative on the
// squares): far above the rounding of the few operations involved.
constexpr double kBrakeBoundMargin = 1e-6;

// One obstacle's direction and the closing speed allowed towards it.
struct BrakeLimit {
  V2 u;
  double allowed;
};

V2 brake_with_limits(const V2& v, std::span<const BrakeLimit> limits) {
  // One cut can undo another (two robots more than 90 degrees apart): repeat the passes until
  // every limit holds; each cut only removes speed, so this settles.
  V2 out = v;
  for (int pass = 0; pass < kBrakePasses; ++pass) {
    bool cut = false;
    for (const BrakeLimit& l : limits) {
      const double closing = out.dot(l.u);
      if (closing <= 0.0) continue;
      if (closing > l.allowed + kBrakeTolerance) {
        out -= (closing - l.allowed) * l.u;
        cut = true;
      }
    }
    if (!cut) return out;
  }
  // Still not settled (a wedge of obstacles): stopping satisfies every limit.
  for (const BrakeLimit& l : limits)
    if (out.dot(l.u) > l.allowed + kBrakeTolerance) return V2::Zero();
  return out;
}
}  // namespace

V2 brake_for_obstacles(const V2& v, const V2& self, std::span<const strategy::Circle> obstacles,
                       double radius, double gap_kept, double amax,
                       std::span<const V2> velocities) {
  // Each obstacle's direction and allowed closing speed do not depend on the velocity: computed
  // once, then the passes only project (no allocation for a team's worth of obstacles).
  // Standing still: no obstacle is closed on, nothing to cut.
  if (v.x() == 0.0 && v.y() == 0.0) return v;
  constexpr std::size_t kInlineLimits = 32;
  std::array<BrakeLimit, kInlineLimits> inline_limits;
  std::vector<BrakeLimit> many;
  if (obstacles.size() > kInlineLimits) many.resize(obstacles.size());
  const std::span<BrakeLimit> store =
      many.empty() ? std::span<BrakeLimit>(inline_limits) : std::span<BrakeLimit>(many);
  // A cut only takes speed away, so no closing speed ever exceeds |v| <= |v.x| + |v.y|: a limit
  // that allows more than that (with a margin far above the rounding) never cuts, and is left
  // out without changing the result.
  const double speed_bound = std::abs(v.x()) + std::abs(v.y()) + kBrakeBoundMargin;
  std::size_t n = 0;
  for (std::size_t k = 0; k < obstacles.size(); ++k) {
    const V2 d = obstacles[k].centre - self;
    const double dist = d.norm();
    if (dist <= 0.0) continue;
    // Closing no faster than a stop at amax before the gap allows (v^2 = 2 a s). One moving
    // away may stop any moment: only the room it would still take braking counts (the safe
    // distance of two braking vehicles, w^2 / 2a more), not its speed; never towards one that
    // closes in by itself.
    double room = std::max(0.0, dist - obstacles[k].radius - radius - gap_kept);
    if (amax > 0.0) {
      // allowed >= sqrt(2 amax room) - |velocity| and |velocity| <= |x| + |y|.
      const double drift =
          k < velocities.size() ? std::abs(velocities[k].x()) + std::abs(velocities[k].y()) : 0.0;
      const double need = speed_bound + drift;
      if (2.0 * amax * room >= need * need * (1.0 + kBrakeBoundMargin)) continue;
    }
    const V2 u = d / dist;
    const double receding = k < velocities.size() ? velocities[k].dot(u) : 0.0;
    if (receding > 0.0 && amax > 0.0) room += receding * receding / (2.0 * amax);
    store[n++] = {u, std::max(0.0, std::sqrt(2.0 * amax * room) + std::min(receding, 0.0))};
  }
  return brake_with_limits(v, std::span<const BrakeLimit>(store.data(), n));
}

DriveCommand drive(const MotionGoal& goal, const SelfState& self,
                   std::span<const strategy::Circle> obstacles, const MotionParams& motion,
                   const RobotBelief& robot, const FieldGeometry& field,
                   std::span<const V2> obstacle_velocities) {
  DriveCommand cmd;
  cmd.handler_on = goal.handler_on;
  cmd.kick = goal.kick;
  cmd.kick_speed = goal.kick_speed;
  cmd.kick_lob_angle = goal.kick_lob_angle;
  const double vmax = std::min(robot.max_speed, goal.speed_limit);

  V2 v = V2::Zero();
  if (goal.velocity_mode) {
    v = goal.velocity;
    const double s = v.norm();
    if (s > vmax) v *= vmax / s;
  } else {
    // Keep the target on the field plus the margin the robots may use outside the lines.
    V2 target = goal.target;
    const double hx = field.half_width() + motion.field_margin;
    const double hy = field.half_length() + motion.field_margin;
    target.x() = std::clamp(target.x(), -hx, hx);
    target.y() = std::clamp(target.y(), -hy, hy);
    V2 via = goal.avoid_obstacles ? sub_target(self.pos, target, obstacles,
                                               robot.radius + motion.obstacle_clearance, motion)
                                  : target;
    if (goal.avoid_extra)
      via = sub_target(self.pos, via, std::span(&goal.extra, 1), robot.radius, motion);
    // A way round an obstacle may not lead through the opponents' goal area either (docs/design.md
    // §3b).
    if (via != target) via = outside_opponent_goal_area(field, motion.goal_area_margin, via);
    const double to_via = (via - self.pos).norm();
    // Through a sub-target the robot need not stop: brake only for the remaining path.
    const double remaining = to_via + (target - via).norm();
    if (to_via > motion.arrive_tolerance * 0.5 || remaining > motion.arrive_tolerance * 0.5) {
      const double speed = approach_speed(remaining, vmax, robot.max_accel, motion.position_gain);
      if (to_via > 0.0) v = (via - self.pos) / to_via * speed;
    }
  }

  v = brake_for_obstacles(v, self.pos, obstacles, robot.radius, motion.contact_gap, robot.max_accel,
                          obstacle_velocities);

  V2 v_robot = to_robot_frame(v, self.theta);
  double omega_max = robot.max_omega;
  if (self.has_ball) {
    v_robot = clip_with_ball(v_robot, robot.with_ball_forward, robot.with_ball_sideways);
    omega_max = robot.with_ball_omega;
  }
  cmd.vx = v_robot.x();
  cmd.vy = v_robot.y();
  cmd.omega = turn_rate(wrap_angle(goal.heading - self.theta), omega_max, robot.max_alpha,
                        motion.heading_gain);
  return cmd;
}

}  // namespace mslsim::agents
