// The only place that turns agents.* configuration keys into agents::AgentParams (DESIGN §5).
// The key table is matches/config/agents.json (units, ranges, sources).
#include "matches/agent_params.h"

namespace mslsim {

agents::AgentParams agent_params(const Config& c) {
  agents::AgentParams p;
  p.rates.worldmodel_hz = c.number("agents.rates.worldmodel_hz");
  p.rates.strategy_hz = c.number("agents.rates.strategy_hz");
  p.rates.evaluation_hz = c.number("agents.rates.evaluation_hz");
  p.model.bdf = c.number("agents.model.bdf");
  p.model.e_n = c.number("agents.model.e_n");
  p.model.e_t = c.number("agents.model.e_t");
  p.model.impact = c.text("agents.model.impact") == "rigid" ? agents::ImpactBelief::Rigid : agents::ImpactBelief::Thesis;
  p.robot.max_speed = c.number("agents.robot.max_speed");
  p.robot.max_accel = c.number("agents.robot.max_accel");
  p.robot.max_omega = c.number("agents.robot.max_omega");
  p.robot.max_alpha = c.number("agents.robot.max_alpha");
  p.robot.with_ball_forward = c.number("agents.robot.with_ball_forward");
  p.robot.with_ball_sideways = c.number("agents.robot.with_ball_sideways");
  p.robot.with_ball_omega = c.number("agents.robot.with_ball_omega");
  p.robot.radius = c.number("agents.robot.radius");
  p.robot.front_offset = c.number("agents.robot.front_offset");
  p.robot.ball_radius = c.number("agents.robot.ball_radius");
  p.robot.max_kick_speed = c.number("agents.robot.max_kick_speed");
  p.worldmodel.ball_sigma_a = c.number("agents.worldmodel.ball_sigma_a");
  p.worldmodel.ball_sigma_b = c.number("agents.worldmodel.ball_sigma_b");
  p.worldmodel.ball_sigma_c = c.number("agents.worldmodel.ball_sigma_c");
  p.worldmodel.ball_accel_sigma = c.number("agents.worldmodel.ball_accel_sigma");
  p.worldmodel.ball_init_speed_sigma = c.number("agents.worldmodel.ball_init_speed_sigma");
  p.worldmodel.ball_gate_sigmas = c.number("agents.worldmodel.ball_gate_sigmas");
  p.worldmodel.ball_lost_timeout = c.number("agents.worldmodel.ball_lost_timeout");
  p.worldmodel.robot_smoothing = c.number("agents.worldmodel.robot_smoothing");
  p.worldmodel.robot_timeout = c.number("agents.worldmodel.robot_timeout");
  p.worldmodel.packet_loss = c.number("agents.worldmodel.packet_loss");
  p.worldmodel.intercept_radius = c.number("agents.worldmodel.intercept_radius");
  p.worldmodel.intercept_rel_speed = c.number("agents.worldmodel.intercept_rel_speed");
  p.worldmodel.bdf_estimate_use = c.flag("agents.worldmodel.bdf_estimate.use");
  p.worldmodel.bdf_estimate_window = c.number("agents.worldmodel.bdf_estimate.window");
  p.worldmodel.bdf_estimate_min_speed = c.number("agents.worldmodel.bdf_estimate.min_speed");
  p.worldmodel.bdf_estimate_clearance = c.number("agents.worldmodel.bdf_estimate.clearance");
  p.roles.goalkeeper_id = c.integer("agents.roles.goalkeeper_id");
  p.roles.attacker_hysteresis = c.number("agents.roles.attacker_hysteresis");
  p.roles.keep_bonus = c.number("agents.roles.keep_bonus");
  p.roles.min_dwell = c.number("agents.roles.min_dwell");
  p.push.dist.lambda_max = c.number("agents.push.ranking.dist.lambda_max");
  p.push.dist.zero_at = c.number("agents.push.ranking.dist.zero_at");
  p.push.push_angle.lambda_max = c.number("agents.push.ranking.push_angle.lambda_max");
  p.push.push_angle.zero_at = c.number("agents.push.ranking.push_angle.zero_at");
  p.push.orientation.lambda_max = c.number("agents.push.ranking.orientation.lambda_max");
  p.push.orientation.zero_at = c.number("agents.push.ranking.orientation.zero_at");
  p.push.zone_goal_half_width = c.number("agents.push.zone.goal_half_width");
  p.push.zone_far_half_width = c.number("agents.push.zone.far_half_width");
  p.push.zone_depth = c.number("agents.push.zone.depth");
  p.push.min_shooter_pusher_dist = c.number("agents.push.min_shooter_pusher_dist");
  p.push.max_pusher_speed = c.number("agents.push.max_pusher_speed");
  p.push.accuracy_offset = c.number("agents.push.accuracy_offset");
  p.push.accuracy_distance = c.number("agents.push.accuracy_distance");
  p.push.poi_count = c.integer("agents.push.poi_count");
  p.push.poi_min_dist = c.number("agents.push.poi_min_dist");
  p.push.poi_max_dist = c.number("agents.push.poi_max_dist");
  p.push.arrival_speed = c.number("agents.push.arrival_speed");
  p.push.target_behind = c.number("agents.push.target_behind");
  p.push.dynamic_push_speed = c.number("agents.push.dynamic_push_speed");
  p.push.finished_margin = c.number("agents.push.finished_margin");
  p.push.track_vel_sigma = c.number("agents.push.track_vel_sigma");
  p.push.target_inset = c.number("agents.push.target_inset");
  p.push.ready_dist = c.number("agents.push.ready_dist");
  p.push.predict_from_kick_heading = c.text("agents.push.pass_prediction") == "kick_heading";
  p.push.ready_angle = c.number("agents.push.ready_angle");
  p.push.ready_timeout = c.number("agents.push.ready_timeout");
  p.skill_selector.weights[0] = c.number("agents.skill_selector.weights.shoot");
  p.skill_selector.weights[1] = c.number("agents.skill_selector.weights.pass");
  p.skill_selector.weights[2] = c.number("agents.skill_selector.weights.dribble");
  p.skill_selector.weights[3] = c.number("agents.skill_selector.weights.lob");
  p.skill_selector.weights[4] = c.number("agents.skill_selector.weights.push");
  p.skill_selector.weights[5] = c.number("agents.skill_selector.weights.receive");
  p.skill_selector.hysteresis = c.number("agents.skill_selector.hysteresis");
  p.skill_selector.shoot_dist.lambda_max = c.number("agents.skill_selector.shoot_dist.lambda_max");
  p.skill_selector.shoot_dist.zero_at = c.number("agents.skill_selector.shoot_dist.zero_at");
  p.skill_selector.shoot_open_max = c.number("agents.skill_selector.shoot_open_max");
  p.skill_selector.goal_samples = c.integer("agents.skill_selector.goal_samples");
  p.skill_selector.pass_dist.lambda_max = c.number("agents.skill_selector.pass_dist.lambda_max");
  p.skill_selector.pass_dist.zero_at = c.number("agents.skill_selector.pass_dist.zero_at");
  p.skill_selector.pass_receiver_weight = c.number("agents.skill_selector.pass_receiver_weight");
  p.skill_selector.pass_min_dist = c.number("agents.skill_selector.pass_min_dist");
  p.skill_selector.pass_pressure_time = c.number("agents.skill_selector.pass_pressure_time");
  p.skill_selector.dribble_max = c.number("agents.skill_selector.dribble_max");
  p.skill_selector.dribble_free_dist = c.number("agents.skill_selector.dribble_free_dist");
  p.skill_selector.dribble_limit = c.number("agents.skill_selector.dribble_limit");
  p.skill_selector.lob_dist.lambda_max = c.number("agents.skill_selector.lob_dist.lambda_max");
  p.skill_selector.lob_dist.zero_at = c.number("agents.skill_selector.lob_dist.zero_at");
  p.skill_selector.lob_ideal_dist = c.number("agents.skill_selector.lob_ideal_dist");
  p.skill_selector.lob_blocked_max = c.number("agents.skill_selector.lob_blocked_max");
  p.skill_selector.receive_offset.lambda_max = c.number("agents.skill_selector.receive_offset.lambda_max");
  p.skill_selector.receive_offset.zero_at = c.number("agents.skill_selector.receive_offset.zero_at");
  p.skill_selector.receive_speed.lambda_max = c.number("agents.skill_selector.receive_speed.lambda_max");
  p.skill_selector.receive_speed.zero_at = c.number("agents.skill_selector.receive_speed.zero_at");
  p.kick.shoot_speed = c.number("agents.kick.shoot_speed");
  p.kick.pass_speed_min = c.number("agents.kick.pass_speed_min");
  p.kick.pass_speed_max = c.number("agents.kick.pass_speed_max");
  p.kick.pass_arrival_speed = c.number("agents.kick.pass_arrival_speed");
  p.kick.lob_speed = c.number("agents.kick.lob_speed");
  p.kick.lob_angle = c.number("agents.kick.lob_angle");
  p.kick.aim_tolerance = c.number("agents.kick.aim_tolerance");
  p.kick.push_aim_tolerance = c.number("agents.kick.push_aim_tolerance");
  p.kick.push_aim_omega = c.number("agents.kick.push_aim_omega");
  p.kick.hold_still_budget = c.number("agents.kick.hold_still_budget");
  p.kick.hold_still_speed = c.number("agents.kick.hold_still_speed");
  p.kick.hold_still_omega = c.number("agents.kick.hold_still_omega");
  p.kick.detect_speed = c.number("agents.kick.detect_speed");
  p.kick.track_vel_sigma = c.number("agents.kick.track_vel_sigma");
  p.kick.reach = c.number("agents.kick.reach");
  p.kick.approach_dist = c.number("agents.kick.approach_dist");
  p.kick.confirm_time = c.number("agents.kick.confirm_time");
  p.motion.planner = c.text("agents.motion.planner") == "time_velocity" ? agents::MotionPlanner::TimeVelocity : agents::MotionPlanner::VelocityLimiting;
  p.motion.position_gain = c.number("agents.motion.position_gain");
  p.motion.heading_gain = c.number("agents.motion.heading_gain");
  p.motion.arrive_tolerance = c.number("agents.motion.arrive_tolerance");
  p.motion.obstacle_clearance = c.number("agents.motion.obstacle_clearance");
  p.motion.field_margin = c.number("agents.motion.field_margin");
  p.motion.contact_gap = c.number("agents.motion.contact_gap");
  p.motion.goal_area_margin = c.number("agents.motion.goal_area_margin");
  p.goalkeeper.line_depth = c.number("agents.goalkeeper.line_depth");
  p.goalkeeper.cover_fraction = c.number("agents.goalkeeper.cover_fraction");
  p.goalkeeper.shot_min_speed = c.number("agents.goalkeeper.shot_min_speed");
  p.defence.block_dist = c.number("agents.defence.block_dist");
  p.defence.mark_dist = c.number("agents.defence.mark_dist");
  p.defence.mark_zone = c.number("agents.defence.mark_zone");
  p.defence.set_piece_man_marking = c.text("agents.defence.set_piece_marking") == "man";
  p.defence.area_margin = c.number("agents.defence.area_margin");
  p.defence.area_settle = c.number("agents.defence.area_settle");
  p.set_play.distance_margin = c.number("agents.set_play.distance_margin");
  p.set_play.taker_wait = c.number("agents.set_play.taker_wait");
  p.set_play.corner_receiver_dist = c.number("agents.set_play.corner_receiver_dist");
  p.set_play.corner_receiver_x = c.number("agents.set_play.corner_receiver_x");
  p.set_play.corner_spot_search = c.number("agents.set_play.corner_spot_search");
  p.set_play.corner_lane_clearance = c.number("agents.set_play.corner_lane_clearance");
  p.set_play.defender_reaction = c.number("agents.set_play.defender_reaction");
  p.set_play.retouch_lock = c.number("agents.set_play.retouch_lock");
  p.mufield.goal_weight = c.number("agents.mufield.goal_weight");
  p.mufield.goal_zero_at = c.number("agents.mufield.goal_zero_at");
  p.mufield.opponent_weight = c.number("agents.mufield.opponent_weight");
  p.mufield.opponent_sigma = c.number("agents.mufield.opponent_sigma");
  p.mufield.sight_weight = c.number("agents.mufield.sight_weight");
  p.mufield.goal_sight_weight = c.number("agents.mufield.goal_sight_weight");
  p.mufield.ball_dist_min = c.number("agents.mufield.ball_dist_min");
  p.mufield.ball_dist_weight = c.number("agents.mufield.ball_dist_weight");
  p.mufield.shot_lane_weight = c.number("agents.mufield.shot_lane_weight");
  p.mufield.shot_lane_width = c.number("agents.mufield.shot_lane_width");
  p.mufield.grid_nx = c.integer("agents.mufield.grid_nx");
  p.mufield.grid_ny = c.integer("agents.mufield.grid_ny");
  // (3.3): the push ranking's maxima sum to at most 1.
  const double push_sum = p.push.dist.lambda_max + p.push.push_angle.lambda_max + p.push.orientation.lambda_max;
  if (push_sum > 1.0 + 1e-9)
    throw InputError("agents.push.ranking.*.lambda_max: the three maxima sum to " + std::to_string(push_sum) +
                     ", expected at most 1 (thesis (3.3))");
  if (p.push.poi_max_dist < p.push.poi_min_dist)
    throw InputError("agents.push.poi_max_dist: expected at least agents.push.poi_min_dist");
  if (p.kick.pass_speed_max < p.kick.pass_speed_min)
    throw InputError("agents.kick.pass_speed_max: expected at least agents.kick.pass_speed_min");
  if (p.defence.area_settle > p.defence.area_margin)
    throw InputError("agents.defence.area_settle: expected at most agents.defence.area_margin");
  return p;
}

}  // namespace mslsim
