#include "agents/corner_features.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "agents/ball_actions.h"
#include "agents/push_play.h"
#include "agents/scene.h"
#include "agents/skill_rankings.h"

namespace mslsim::agents {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The distance from p to the segment a-b.
double segment_distance(const V2& p, const V2& a, const V2& b) {
  const V2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double u = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + u * ab)).norm();
}

struct SpotToGoal {
  double line_dist, goal_dist, goal_angle;
};
SpotToGoal spot_to_goal(const Scene& s, const V2& spot) {
  const double line = s.field->half_length() - spot.y();
  return {line, (s.opp_goal() - spot).norm(), std::atan2(std::abs(spot.x()), line)};
}

}  // namespace

double ball_travel_time(double dist, double speed, double bdf) {
  if (speed <= 0.0) return kNaN;
  if (bdf >= 0.0) return dist / speed;
  // (3.5): v^2 = v0^2 + 2 bdf d; t = (v - v0) / bdf, or v0 / -bdf when it stops short.
  const double v2 = speed * speed + 2.0 * bdf * dist;
  return v2 <= 0.0 ? speed / -bdf : (std::sqrt(v2) - speed) / bdf;
}

CornerFeatures corner_features(const CornerFeatureInputs& in) {
  const Scene& s = in.s;
  const AgentParams& p = *s.params;
  const PushPlan& push = in.push;
  CornerFeatures f;
  f.receiver_x = in.receiver_spot.x();
  f.receiver_y = in.receiver_spot.y();
  f.receiver_lateral = in.ball.x() < 0.0 ? -f.receiver_x : f.receiver_x;
  const SpotToGoal r = spot_to_goal(s, in.receiver_spot);
  f.receiver_line_dist = r.line_dist;
  f.receiver_goal_dist = r.goal_dist;
  f.receiver_goal_angle = r.goal_angle;
  f.pusher_x = in.pusher_spot.x();
  f.pusher_y = in.pusher_spot.y();
  const SpotToGoal q = spot_to_goal(s, in.pusher_spot);
  f.pusher_line_dist = q.line_dist;
  f.pusher_goal_dist = q.goal_dist;
  f.pusher_goal_angle = q.goal_angle;
  f.pass_length = (in.receiver_spot - in.ball).norm();
  f.pass_time = ball_travel_time(f.pass_length, pass_kick_speed(s, f.pass_length), s.bdf);
  // The push's POI as the taker would aim it: the mu-field's, or (nothing ranked) the middle of
  // the range on the line to the push target (agents/restart_taker.h).
  V2 poi = push.poi;
  if (!push.found) {
    const V2 target = push_target(s, in.pusher_spot, in.receiver_id);
    poi = in.pusher_spot + (target - in.pusher_spot).normalized() * planned_poi_distance(p.push);
  }
  f.poi_x = poi.x();
  f.poi_y = poi.y();
  f.push_pass_length = (poi - in.ball).norm();
  f.push_pass_time =
      ball_travel_time(f.push_pass_length,
                       kick_speed_for(f.push_pass_length, p.push.arrival_speed, s.bdf,
                                      p.kick.pass_speed_min, p.kick.pass_speed_max),
                       s.bdf);
  f.d_s = (poi - in.pusher_spot).norm();
  f.poi_target_dist = push.ranking.dist;
  f.open_goal_width =
      goal_view(s, poi, in.receiver_id).open_fraction *
      (s.field->goal_width - 2.0 * (s.field->goal_post_radius + p.robot.ball_radius));
  // The keeper: the opponent nearest the goal's centre; the field defenders: the others.
  std::size_t keeper = s.opponents.size();
  double keeper_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < s.opponents.size(); ++i) {
    const double d = (s.opponents[i].centre - s.opp_goal()).norm();
    if (d < keeper_d) {
      keeper_d = d;
      keeper = i;
    }
  }
  f.keeper_x = f.keeper_y = f.keeper_poi_dist = kNaN;
  if (keeper < s.opponents.size()) {
    f.keeper_x = s.opponents[keeper].centre.x();
    f.keeper_y = s.opponents[keeper].centre.y();
    f.keeper_poi_dist = (s.opponents[keeper].centre - poi).norm();
  }
  f.defender_pass_line_dist = f.defender_spot_dist = kNaN;
  for (std::size_t i = 0; i < s.opponents.size(); ++i) {
    if (i == keeper) continue;
    const V2& c = s.opponents[i].centre;
    const double line = segment_distance(c, in.ball, in.receiver_spot),
                 spot = (c - in.receiver_spot).norm();
    f.defender_pass_line_dist =
        std::isnan(f.defender_pass_line_dist) ? line : std::min(f.defender_pass_line_dist, line);
    f.defender_spot_dist =
        std::isnan(f.defender_spot_dist) ? spot : std::min(f.defender_spot_dist, spot);
  }
  const strategy::PushRanking& k = push.ranking;
  f.push_rank = push.found ? k.value : 0.0;
  f.push_soft = in.push_soft;
  f.push_dist_rank = k.dist_rank;
  f.push_angle = k.push_angle;
  f.push_angle_rank = k.push_angle_rank;
  f.push_rotation = k.required_rotation;
  f.push_orientation_rank = k.orientation_rank;
  f.push_hard_ok = push.found && k.failed == strategy::PushHardCondition::None ? 1.0 : 0.0;
  f.pass_rank = in.pass_rank;
  f.pass_soft = in.pass_soft;
  return f;
}

std::span<const CornerFeatureField> corner_feature_fields() {
  using F = CornerFeatures;
  static constexpr CornerFeatureField kFields[] = {
      {"receiver_x", "m", &F::receiver_x},
      {"receiver_y", "m", &F::receiver_y},
      {"receiver_lateral", "m", &F::receiver_lateral},
      {"receiver_line_dist", "m", &F::receiver_line_dist},
      {"receiver_goal_dist", "m", &F::receiver_goal_dist},
      {"receiver_goal_angle", "rad", &F::receiver_goal_angle},
      {"pusher_x", "m", &F::pusher_x},
      {"pusher_y", "m", &F::pusher_y},
      {"pusher_line_dist", "m", &F::pusher_line_dist},
      {"pusher_goal_dist", "m", &F::pusher_goal_dist},
      {"pusher_goal_angle", "rad", &F::pusher_goal_angle},
      {"pass_length", "m", &F::pass_length},
      {"pass_time", "s", &F::pass_time},
      {"push_pass_length", "m", &F::push_pass_length},
      {"push_pass_time", "s", &F::push_pass_time},
      {"poi_x", "m", &F::poi_x},
      {"poi_y", "m", &F::poi_y},
      {"d_s", "m", &F::d_s},
      {"poi_target_dist", "m", &F::poi_target_dist},
      {"open_goal_width", "m", &F::open_goal_width},
      {"defender_pass_line_dist", "m", &F::defender_pass_line_dist},
      {"defender_spot_dist", "m", &F::defender_spot_dist},
      {"keeper_x", "m", &F::keeper_x},
      {"keeper_y", "m", &F::keeper_y},
      {"keeper_poi_dist", "m", &F::keeper_poi_dist},
      {"push_rank", "1", &F::push_rank},
      {"push_soft", "1", &F::push_soft},
      {"push_dist_rank", "1", &F::push_dist_rank},
      {"push_angle", "rad", &F::push_angle},
      {"push_angle_rank", "1", &F::push_angle_rank},
      {"push_rotation", "rad", &F::push_rotation},
      {"push_orientation_rank", "1", &F::push_orientation_rank},
      {"push_hard_ok", "1", &F::push_hard_ok},
      {"pass_rank", "1", &F::pass_rank},
      {"pass_soft", "1", &F::pass_soft},
  };
  return kFields;
}

}  // namespace mslsim::agents
