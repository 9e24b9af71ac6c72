#include "agents/skill_rankings.h"

#include "agents/housing.h"
#include "agents/keeper_partial.h"
#include "agents/run_up.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mslsim::agents {

namespace {
strategy::PartialRankingParams sp(const PartialRankingParams& p) {
  return {p.lambda_max, p.zero_at};
}
}  // namespace

double rising_ranking(double x, double lambda_max, double full) {
  if (full <= 0.0) return lambda_max;
  return lambda_max * std::clamp(x / full, 0.0, 1.0);
}

double shoot_ranking(const Scene& s, const V2& from) {
  if (from.y() < 0.0) return 0.0;
  const auto& p = s.params->skill_selector;
  const double dist = (s.opp_goal() - from).norm();
  const GoalView view = goal_view(s, from);
  if (view.open_fraction <= 0.0) return 0.0;
  return strategy::partial_ranking(dist, sp(p.shoot_dist)) + p.shoot_open_max * view.open_fraction;
}

double pass_ranking(const Scene& s, const V2& from, const RobotTrack& mate) {
  const auto& p = s.params->skill_selector;
  if (!mate.valid) return 0.0;
  const double len = (mate.pos - from).norm();
  if (len < p.pass_min_dist) return 0.0;
  // The lane ends at the receiver's mouth side: stop short of its housing.
  const V2 end = from + (mate.pos - from) * ((len - s.params->robot.radius) / len);
  if (!lane_free(from, end, s.opponents, s.params->robot.ball_radius)) return 0.0;
  return soft_pass_ranking(s, from, mate) * receiver_freedom(s, from, mate.pos);
}

int best_pass_target(const Scene& s, int self_id) {
  int best = 0;
  double value = 0.0;
  const V2 from = s.ball.valid ? s.ball.pos : s.self.pos;
  for (const RobotTrack& m : s.mates) {
    if (!m.valid || m.id == self_id || m.id == s.params->roles.goalkeeper_id) continue;
    const double r = pass_ranking(s, from, m);
    if (r > value) {
      value = r;
      best = m.id;
    }
  }
  return best;
}

double soft_pass_ranking(const Scene& s, const V2& from, const RobotTrack& mate) {
  const auto& p = s.params->skill_selector;
  if (!mate.valid) return 0.0;
  const double len = (mate.pos - from).norm();
  if (len < p.pass_min_dist) return 0.0;
  return strategy::partial_ranking(len, sp(p.pass_dist)) +
         p.pass_receiver_weight * shoot_ranking(s, mate.pos);
}

LobPass lob_pass(const Scene& s, const V2& from, const RobotTrack& mate) {
  const AgentParams& p = *s.params;
  const auto& sel = p.skill_selector;
  LobPass lob;
  if (sel.lob_pass_factor <= 0.0 || !mate.valid) return lob;
  const double len = (mate.pos - from).norm();
  if (len < sel.pass_min_dist) return lob;
  const V2 u = (mate.pos - from) / len;
  const strategy::LobBelief belief{p.model.gravity, p.model.floor_restitution};
  const double catch_height = p.robot.ball_radius;
  const double mouth = p.robot.front_offset + p.robot.ball_radius;
  const auto speed = strategy::lob_speed_for_catch(
      len - mouth - p.kick.lob_pass_catch_margin, p.kick.lob_pass_angle, catch_height,
      p.kick.pass_speed_min, p.robot.max_lob_speed, belief);
  const strategy::LobFlight flight =
      strategy::lob_flight(*speed, p.kick.lob_pass_angle, catch_height, belief);
  const double over = p.robot.height + p.kick.lob_pass_clearance;
  for (const strategy::Circle& o : s.opponents) {
    const V2 rel = o.centre - from;
    const double along = rel.dot(u);
    const double across = std::abs(rel.x() * u.y() - rel.y() * u.x());
    if (across >= o.radius + p.robot.ball_radius || along + o.radius <= 0.0 ||
        along - o.radius >= len)
      continue;
    // Under the first flight it must pass above the whole housing (the flight is concave: its
    // lowest point over the housing is at one of its edges); where it bounces or rolls, no one.
    if (along - o.radius <= 0.0 || along + o.radius >= flight.first_landing) return lob;
    if (std::min(strategy::lob_height_at(*speed, p.kick.lob_pass_angle, along - o.radius, belief),
                 strategy::lob_height_at(*speed, p.kick.lob_pass_angle, along + o.radius, belief)) <
        over)
      return lob;
  }
  const double arrival =
      sel.receive_speed.lambda_max > 0.0
          ? strategy::partial_ranking(flight.horizontal_speed, sp(sel.receive_speed)) /
                sel.receive_speed.lambda_max
          : 1.0;
  lob.found = true;
  lob.speed = *speed;
  lob.angle = p.kick.lob_pass_angle;
  lob.catchable_from = flight.catchable_from;
  lob.ranking = sel.lob_pass_factor * soft_pass_ranking(s, from, mate) *
                receiver_freedom(s, from, mate.pos) * arrival;
  return lob;
}

double soft_push_ranking(const strategy::PushRanking& r) {
  // The (3.2) partials the ranking sums when no hard condition fails.
  return r.dist_rank + r.push_angle_rank + r.orientation_rank + r.keeper_rank;
}

double receiver_freedom(const Scene& s, const V2& from, const V2& receiver) {
  const AgentParams& p = *s.params;
  const auto& sel = p.skill_selector;
  if (sel.pass_pressure_time <= 0.0) return 1.0;
  // Receive, turn from the passer to the goal with the ball, shoot (§1.2: ball handling is
  // slow): the time it needs against the time the nearest opponent needs to get there.
  const V2 facing = from - receiver, to_goal = s.opp_goal() - receiver;
  const double turn = std::abs(
      wrap_angle(std::atan2(to_goal.y(), to_goal.x()) - std::atan2(facing.y(), facing.x())));
  const double needs = turn / p.robot.with_ball_omega;
  const double keeper_line = s.field->half_length() - s.field->goal_area_depth;
  double arrives = std::numeric_limits<double>::infinity();
  for (const strategy::Circle& o : s.opponents) {
    if (o.centre.y() > keeper_line && std::abs(o.centre.x()) < 0.5 * s.field->goal_area_width)
      continue;  // the keeper stays home
    const double gap = std::max(0.0, (o.centre - receiver).norm() - o.radius - p.robot.radius);
    arrives = std::min(arrives, gap / p.robot.max_speed);
  }
  return std::clamp((arrives - needs) / sel.pass_pressure_time, 0.0, 1.0);
}

double dribble_ranking(const Scene& s, double dribbled) {
  const auto& p = s.params->skill_selector;
  if (dribbled >= p.dribble_limit) return 0.0;
  const V2 from = s.self.pos;
  const V2 dir = (s.opp_goal() - from).normalized();
  const double corridor = 2.0 * s.params->robot.radius;
  double free = (s.opp_goal() - from).norm();
  for (const strategy::Circle& o : s.opponents) {
    const V2 rel = o.centre - from;
    const double along = rel.dot(dir);
    const double across = std::abs(rel.x() * dir.y() - rel.y() * dir.x());
    if (along > 0.0 && across < corridor + o.radius) free = std::min(free, along);
  }
  return rising_ranking(free, p.dribble_max, p.dribble_free_dist);
}

double lob_ranking(const Scene& s, const V2& from) {
  if (from.y() < 0.0) return 0.0;
  const auto& p = s.params->skill_selector;
  const double dist = (s.opp_goal() - from).norm();
  const GoalView view = goal_view(s, from);
  const double distance_part =
      strategy::partial_ranking(std::abs(dist - p.lob_ideal_dist), sp(p.lob_dist));
  return distance_part +
         p.lob_blocked_max * (1.0 - view.open_fraction) * (distance_part > 0.0 ? 1.0 : 0.0);
}

double receive_ranking(const Scene& s, const V2& receiver) {
  const auto& p = s.params->skill_selector;
  if (!s.ball.valid) return 0.0;
  const double speed = s.ball.vel.norm();
  if (speed <= 0.0) return 0.0;
  const V2 dir = s.ball.vel / speed;
  const V2 rel = receiver - s.ball.pos;
  const double along = rel.dot(dir);
  if (along <= 0.0) return 0.0;  // the ball moves away
  const strategy::BallTravel travel =
      strategy::ball_time_to_distance(s.ball_motion(), along, s.ball_belief());
  if (!travel.reached) return 0.0;
  const double offset = std::abs(rel.x() * dir.y() - rel.y() * dir.x());
  const double arrival = std::max(0.0, speed + s.bdf * travel.time);
  return strategy::partial_ranking(offset, sp(p.receive_offset)) +
         strategy::partial_ranking(arrival, sp(p.receive_speed));
}

strategy::PushRankingParams push_ranking_params(const AgentParams& p, const FieldGeometry& /*f*/) {
  strategy::PushRankingParams r;
  r.dist = sp(p.push.dist);
  r.push_angle = sp(p.push.push_angle);
  r.orientation = sp(p.push.orientation);
  r.keeper = sp(p.push.keeper);
  const double expansion =
      strategy::expansion_from_accuracy(p.push.accuracy_offset, p.push.accuracy_distance);
  r.ball_path = {p.robot.ball_radius, 0.0};
  r.pushed_path = {p.robot.ball_radius, expansion};
  r.pusher_path = {p.robot.radius, 0.0};
  r.zone_depth = p.push.zone_depth;
  r.zone_near_half_width = p.push.zone_goal_half_width;
  r.zone_far_half_width = p.push.zone_far_half_width;
  r.min_shooter_distance = p.push.min_shooter_pusher_dist;
  r.max_pusher_speed = p.push.max_pusher_speed;
  r.coeffs = {p.model.e_n, p.model.e_t};
  return r;
}

strategy::PushSituation push_situation(const Scene& s, const V2& shooter, int shooter_id,
                                       const strategy::RobotPose& pusher, const V2& pusher_vel,
                                       int pusher_id, const V2& target, bool ball_shot) {
  strategy::PushSituation ps;
  ps.ball = s.ball.valid ? s.ball.pos : shooter;
  ps.shooter = shooter;
  ps.pusher = pusher;
  ps.pusher_vel = pusher_vel;
  ps.target = target;
  ps.ball_radius = s.params->robot.ball_radius;
  ps.goal_line_y = s.field->half_length();
  ps.ball_shot = ball_shot;
  ps.obstacles = s.opponents;
  for (const RobotTrack& m : s.mates)
    if (m.valid && m.id != shooter_id && m.id != pusher_id)
      ps.obstacles.push_back({m.pos, s.params->robot.radius});
  return ps;
}

V2 push_target(const Scene& s, const V2& pusher, int pusher_id) {
  V2 target = goal_view(s, pusher, pusher_id).aim;
  const double post = 0.5 * s.field->goal_width - s.params->push.target_inset;
  target.x() = std::clamp(target.x(), -post, post);
  return target;
}

PushPlan plan_push(const Scene& s, const V2& shooter, int shooter_id, const RobotTrack& pusher,
                   bool ball_shot) {
  const AgentParams& p = *s.params;
  PushPlan plan;
  if (!pusher.valid) return plan;
  plan.target = push_target(s, pusher.pos, pusher.id);
  const V2 to_target = plan.target - pusher.pos;
  const double len = to_target.norm();
  if (len <= p.push.poi_min_dist) return plan;
  const V2 dir = to_target / len;
  const strategy::PushRankingParams rp = push_ranking_params(p, *s.field);
  strategy::PushSituation ps = push_situation(s, shooter, shooter_id, {pusher.pos, pusher.theta},
                                              pusher.vel, pusher.id, plan.target, ball_shot);
  ps.surfaces = push_surfaces(s.params->robot).list;
  const double d_max = std::min(p.push.poi_max_dist, len - p.robot.radius);
  const int n = std::max(2, p.push.poi_count);
  double best = 0.0;
  for (int i = 0; i < n; ++i) {
    const double d = p.push.poi_min_dist + (d_max - p.push.poi_min_dist) * i / std::max(1, n - 1);
    ps.poi = pusher.pos + dir * d;
    if (rp.keeper.lambda_max > 0.0) {  // the keeper partial: the pass to this POI, then the push
      const PlannedPass pass = planned_pass(ps.ball, ps.poi, p.push.arrival_speed, p.model.bdf,
                                            p.kick.pass_speed_min, p.kick.pass_speed_max);
      ps.keeper_overlap = push_keeper_overlap(s, ps.poi, plan.target, pass.v1, pass.time);
    }
    const strategy::PushRanking r = strategy::push_ranking(ps, rp);
    // The largest value on the line (ties: the nearer POI, less travel for the pusher).
    if (r.value > best) {
      best = r.value;
      plan.found = true;
      plan.poi = ps.poi;
      plan.ranking = r;
    }
    if (i == 0 && !plan.found) plan.ranking = r;  // why the nearest candidate fails
  }
  return plan;
}

}  // namespace mslsim::agents
