#include "agents/scene.h"

#include <algorithm>
#include <array>

namespace mslsim::agents {

void build_scene(Scene& s, const WorldModel& wm, double t, const AgentParams& params,
                 const FieldGeometry& field) {
  s.t = t;
  s.field = &field;
  s.params = &params;
  s.self_id = wm.self_id();
  s.self = {wm.self_pos(), wm.self_vel(), wm.self_theta(), wm.has_ball()};
  s.ball = wm.ball();
  s.bdf = wm.bdf();
  s.mates = wm.teammates();
  s.opponents.clear();
  s.obstacles.clear();
  s.obstacle_vel.clear();
  for (const RobotTrack& o : wm.opponents()) {
    if (!o.valid) continue;
    // A sighting is a vision latency (and up to a frame) old: where the opponent is now, as the
    // own pose is (a robot at 3 m/s is 0.3-0.45 m on; braking on the old place charges it).
    const V2 now = o.pos + o.vel * std::clamp(t - o.t_seen, 0.0, params.worldmodel.robot_timeout);
    s.opponents.push_back({now, params.robot.radius});
    s.obstacles.push_back({now, params.robot.radius});
    s.obstacle_vel.push_back(o.vel);
  }
  // Team-mates' poses come brought to now by the worldmodel (shared packets).
  for (const RobotTrack& m : s.mates)
    if (m.valid && m.id != s.self_id) {
      s.obstacles.push_back({m.pos, params.robot.radius});
      s.obstacle_vel.push_back(m.vel);
    }
}

bool lane_free(const V2& from, const V2& to, std::span<const strategy::Circle> obstacles,
               double half_width, double expansion) {
  strategy::Trapezium shape;
  shape.start_half_width = half_width;
  shape.expansion = expansion;
  return strategy::trapezium_free(from, to, shape, obstacles);
}

GoalView goal_view(const Scene& s, const V2& from, int shooter_id) {
  const FieldGeometry& f = *s.field;
  const AgentParams& p = *s.params;
  const double half = 0.5 * f.goal_width - f.goal_post_radius - p.robot.ball_radius;
  const int n = std::max(2, p.skill_selector.goal_samples);
  // A team-mate in the line stops the ball as well as an opponent does; a robot standing on
  // `from` itself (the view from a mate's own spot) is the shooter, not a blocker.
  std::array<strategy::Circle, kMaxOpponentTracks + kRobotsPerTeam> blockers{};
  std::size_t nb = 0;
  const bool skip_mate =
      shooter_id >= 1 && shooter_id <= kRobotsPerTeam && s.mates[shooter_id - 1].valid;
  for (const strategy::Circle& c : s.obstacles)
    if (nb < blockers.size() && (c.centre - from).norm() > c.radius &&
        !(skip_mate && c.centre == s.mates[shooter_id - 1].pos))
      blockers[nb++] = c;
  const std::span<const strategy::Circle> in_the_way(blockers.data(), nb);
  GoalView view;
  int open = 0, best_len = 0, best_start = 0, run = 0;
  for (int i = 0; i < n; ++i) {
    const V2 point(-half + 2.0 * half * i / (n - 1), f.half_length());
    const bool free = lane_free(from, point, in_the_way, p.robot.ball_radius);
    if (free) {
      ++open;
      ++run;
      if (run > best_len) {
        best_len = run;
        best_start = i - run + 1;
      }
    } else {
      run = 0;
    }
  }
  view.open_fraction = static_cast<double>(open) / n;
  const double mid = best_len > 0 ? best_start + 0.5 * (best_len - 1) : 0.5 * (n - 1);
  view.aim = V2(-half + 2.0 * half * mid / (n - 1), f.half_length());
  return view;
}

}  // namespace mslsim::agents
