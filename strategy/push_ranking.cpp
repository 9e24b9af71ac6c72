// Push ranking (§3.3.1.2): hard conditions, the partial ranking (3.2), the obstacle trapezium
// (§3.3.1.1) and the POI chosen by the line mu-field.
#include <algorithm>
#include <cmath>
#include <limits>

#include "strategy/strategy.h"

namespace mslsim::strategy {

double partial_ranking(double x, const PartialRankingParams& p) {
  // (3.2)
  return std::min(p.lambda_max, std::max(0.0, -p.lambda_max / p.zero_at * x + p.lambda_max));
}

bool trapezium_free(const Vec2& from, const Vec2& to, const Trapezium& shape,
                    std::span<const Circle> obstacles) {
  const Vec2 d = to - from;
  const double len = d.norm();
  const Vec2 u = len > 0.0 ? Vec2(d / len) : Vec2(1.0, 0.0);
  for (const Circle& c : obstacles) {
    const Vec2 rel = c.centre - from;
    const double along = rel.dot(u);
    if (len == 0.0) {
      if (rel.norm() <= shape.start_half_width + c.radius) return false;
      continue;
    }
    if (along < -c.radius || along > len + c.radius) continue;
    // The half-width where the circle's centre projects: conservative near both ends.
    const double half = shape.start_half_width + shape.expansion * std::clamp(along, 0.0, len);
    const double across = std::abs(u.x() * rel.y() - u.y() * rel.x());
    if (across <= half + c.radius) return false;
  }
  return true;
}

double expansion_from_accuracy(double offset, double distance) {
  return offset / distance;  // tan of the angular offset of (3.26)
}

const char* to_string(PushHardCondition c) {
  switch (c) {
    case PushHardCondition::None: return "none";
    case PushHardCondition::BallPathBlocked: return "ball_path_blocked";
    case PushHardCondition::PushedPathBlocked: return "pushed_path_blocked";
    case PushHardCondition::PusherPathBlocked: return "pusher_path_blocked";
    case PushHardCondition::PoiInOwnHalf: return "poi_in_own_half";
    case PushHardCondition::PusherOutsideZone: return "pusher_outside_zone";
    case PushHardCondition::ShooterTooClose: return "shooter_too_close";
    case PushHardCondition::PusherTooFast: return "pusher_too_fast";
  }
  return "unknown";
}

namespace {

bool inside_zone(const Vec2& p, const PushRankingParams& k, double goal_line_y) {
  const double from_line = goal_line_y - p.y();  // 0 at the goal line, depth at the far edge
  if (from_line < 0.0 || from_line > k.zone_depth) return false;
  const double f = from_line / k.zone_depth;
  const double half = k.zone_near_half_width + f * (k.zone_far_half_width - k.zone_near_half_width);
  return std::abs(p.x()) <= half;
}

PushHardCondition first_failed(const PushSituation& s, const PushRankingParams& k) {
  if (!trapezium_free(s.ball, s.poi, k.ball_path, s.obstacles))
    return PushHardCondition::BallPathBlocked;
  if (!trapezium_free(s.pusher.pos, s.target, k.pushed_path, s.obstacles))
    return PushHardCondition::PushedPathBlocked;
  if (!trapezium_free(s.pusher.pos, s.poi, k.pusher_path, s.obstacles))
    return PushHardCondition::PusherPathBlocked;
  if (!(s.poi.y() > 0.0)) return PushHardCondition::PoiInOwnHalf;
  if (!inside_zone(s.pusher.pos, k, s.goal_line_y)) return PushHardCondition::PusherOutsideZone;
  if (!s.ball_shot) {
    if ((s.shooter - s.pusher.pos).norm() < k.min_shooter_distance)
      return PushHardCondition::ShooterTooClose;
    if (s.pusher_vel.norm() > k.max_pusher_speed) return PushHardCondition::PusherTooFast;
  }
  return PushHardCondition::None;
}

}  // namespace

PushRanking push_ranking(const PushSituation& s, const PushRankingParams& k) {
  PushRanking r;
  const Vec2 incoming = s.poi - s.ball, outgoing = s.target - s.poi;
  r.dist = outgoing.norm();
  r.push_angle = incoming.norm() > 0.0 && outgoing.norm() > 0.0
                     ? std::abs(push_angle(incoming, outgoing))
                     : 0.0;
  // Required rotation: the static-push surface rotation at the POI, over every push surface.
  const PushSolution sol = solve_static_push(incoming, outgoing, k.coeffs);
  r.phi_s = sol.phi_s;
  static const std::vector<PushSurface> kCentreSurface{PushSurface{}};
  const auto& surfaces = s.surfaces.empty() ? kCentreSurface : s.surfaces;
  r.required_rotation = std::numeric_limits<double>::infinity();
  // Only the heading of pose_for_push is needed, and its first term (the direction of the
  // surface normal R(-phi_s) (0, 1)) is the same for every surface: the same expressions as
  // pose_for_push, evaluated once (this loop is the agents' hottest at a restart).
  const double normal_direction = std::atan2(std::cos(sol.phi_s), std::sin(sol.phi_s));
  for (const PushSurface& f : surfaces) {
    const double heading = wrap_angle(normal_direction - f.normal_angle);  // pose_for_push's phi_f
    r.required_rotation =
        std::min(r.required_rotation, std::abs(wrap_angle(heading - s.pusher.heading)));
  }
  r.dist_rank = partial_ranking(r.dist, k.dist);
  r.push_angle_rank = partial_ranking(r.push_angle, k.push_angle);
  r.orientation_rank = partial_ranking(r.required_rotation, k.orientation);
  // (3.2) of the keeper's overlap (docs/design.md §4): off, it adds an exact 0.
  r.keeper_rank = k.keeper.lambda_max > 0.0 ? partial_ranking(s.keeper_overlap, k.keeper) : 0.0;
  r.failed = first_failed(s, k);
  r.value = r.failed == PushHardCondition::None
                ? r.dist_rank + r.push_angle_rank + r.orientation_rank + r.keeper_rank
                : 0.0;
  return r;
}

PoiChoice choose_poi(const PushSituation& s, const PushRankingParams& k, int n) {
  PoiChoice out;
  const int m = std::max(n, 2);
  std::vector<Vec2> points;
  for (int i = 1; i <= m; ++i)
    points.push_back(s.pusher.pos + (s.target - s.pusher.pos) * (static_cast<double>(i) / (m + 1)));
  Eigen::ArrayXd values(m);
  std::vector<PushRanking> rankings;
  PushSituation c = s;
  for (int i = 0; i < m; ++i) {
    c.poi = points[static_cast<std::size_t>(i)];
    rankings.push_back(push_ranking(c, k));
    values(i) = rankings.back().value;
  }
  out.values.assign(values.data(), values.data() + m);
  const auto maxima = line_maxima(values, points, 1);
  if (!maxima.empty() && maxima.front().value > 0.0) {
    out.found = true;
    out.poi = maxima.front().pos;
    out.ranking = rankings[static_cast<std::size_t>(maxima.front().i)];
  }
  return out;
}

}  // namespace mslsim::strategy
