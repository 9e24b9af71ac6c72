#include "agents/keeper_aim.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace mslsim::agents {

namespace {
// Points along the ball's path at which the keeper's reach is judged (the path is a few metres:
// a few cm apart, finer than the keeper's reach).
constexpr int kPathSamples = 32;
}  // namespace

double reach_from_rest(double t, double vmax, double amax) {
  if (t <= 0.0 || amax <= 0.0) return 0.0;
  const double t_full = vmax / amax;  // bang-bang: v = a t until vmax
  if (t <= t_full) return 0.5 * amax * t * t;
  return 0.5 * amax * t_full * t_full + vmax * (t - t_full);
}

V2 keeper_at_push(const KeeperAimInput& in) {
  V2 k = in.keeper + in.keeper_vel * std::max(0.0, in.t_to_push);
  k.x() = std::clamp(k.x(), -in.goal_half_width, in.goal_half_width);
  return k;
}

double keeper_margin(const KeeperAimInput& in, const V2& aim) {
  const V2 k = keeper_at_push(in);
  const V2 path = aim - in.poi;
  const double len = path.norm();
  if (len <= 0.0 || in.ball_speed <= 0.0) return -std::numeric_limits<double>::infinity();
  double least = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= kPathSamples; ++i) {
    const double f = static_cast<double>(i) / kPathSamples;
    const V2 q = in.poi + f * path;
    const double t = f * len / in.ball_speed;  // the ball's time from the push to q
    const double run = reach_from_rest(t - in.reaction, in.keeper_vmax, in.keeper_amax);
    least = std::min(least, (q - k).norm() - in.reach - run);
  }
  return least;
}

KeeperAim keeper_aim(const KeeperAimInput& in, const V2& previous, double hysteresis) {
  KeeperAim best;
  const double half = in.goal_half_width - in.inset;
  const int n = std::max(2, in.samples);
  double best_margin = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    const V2 point(-half + 2.0 * half * i / (n - 1), in.goal_line_y);
    if (!lane_free(in.poi, point, in.blockers, in.ball_radius)) continue;
    const double m = keeper_margin(in, point);
    const bool nearer = (point - previous).norm() < (best.aim - previous).norm();
    if (!best.found || m > best_margin || (m == best_margin && nearer)) {
      best.found = true;
      best.aim = point;
      best_margin = m;
    }
  }
  if (!best.found) return best;
  best.margin = best_margin;
  // The kept aim stays unless the best beats it clearly (and its lane is still free).
  const bool keep = std::abs(previous.y() - in.goal_line_y) < 1e-9 &&
                    std::abs(previous.x()) <= half &&
                    lane_free(in.poi, previous, in.blockers, in.ball_radius);
  if (keep) {
    const double kept = keeper_margin(in, previous);
    if (best_margin < kept + hysteresis) {
      best.aim = previous;
      best.margin = kept;
    }
  }
  return best;
}

int keeper_index(const Scene& s) {
  int best = -1;
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < s.opponents.size(); ++i) {
    const double d = (s.opponents[i].centre - s.opp_goal()).norm();
    if (d < nearest) {
      nearest = d;
      best = static_cast<int>(i);
    }
  }
  return best;
}

KeeperAimInput keeper_aim_input(const Scene& s, int k, const V2& poi, double ball_speed,
                                double t_to_push) {
  const AgentParams& p = *s.params;
  const auto ki = static_cast<std::size_t>(k);
  KeeperAimInput in;
  in.poi = poi;
  in.ball_speed = ball_speed;
  in.t_to_push = t_to_push;
  in.keeper = s.opponents[ki].centre;
  in.keeper_vel = ki < s.obstacle_vel.size() ? s.obstacle_vel[ki] : V2::Zero();
  in.reach = p.push.keeper_reach;
  in.reaction = p.push.keeper_reaction;
  in.keeper_vmax = p.robot.max_speed;
  in.keeper_amax = p.robot.max_accel;
  in.goal_line_y = s.field->half_length();
  in.goal_half_width = 0.5 * s.field->goal_width;
  in.inset = p.push.keeper_aim_inset;
  in.samples = p.push.keeper_aim_samples;
  in.ball_radius = p.robot.ball_radius;
  return in;
}

V2 keeper_aim_target(const Scene& s, const V2& poi, double ball_speed, double t_to_push,
                     const V2& previous) {
  const AgentParams& p = *s.params;
  const int k = keeper_index(s);
  if (k < 0) return previous;
  const auto ki = static_cast<std::size_t>(k);
  std::array<strategy::Circle, kMaxOpponentTracks + kRobotsPerTeam> others{};
  std::size_t n = 0;
  for (std::size_t i = 0; i < s.opponents.size() && n < others.size(); ++i)
    if (i != ki) others[n++] = s.opponents[i];
  KeeperAimInput in = keeper_aim_input(s, k, poi, ball_speed, t_to_push);
  in.blockers = std::span<const strategy::Circle>(others.data(), n);
  const KeeperAim aim = keeper_aim(in, previous, p.push.keeper_aim_hysteresis);
  return aim.found ? aim.aim : previous;
}

}  // namespace mslsim::agents
