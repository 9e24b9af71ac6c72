// The only place that turns agents.* configuration keys into agents::AgentParams (docs/design.md
// §5). The key table is matches/config/agents.json (units, ranges, sources); the binding below is
// the only list of which key sets which field (the fields' in-class defaults are the schema's,
// tests/agents/test_agent_params.cpp).
#include "matches/config/agent_params.h"

#include "matches/config/config_rules.h"
#include "matches/config/corner_model_file.h"

#include <vector>

#include "engine/engine.h"

namespace mslsim {

// Named, not anonymous: the three binding tables each have their own P and helpers, and a unity
// build may compile them as one unit.
namespace agent_keys {

using agents::Deliberation;
using agents::ImpactBelief;
using agents::MotionPlanner;
using P = agents::AgentParams;

AgentParamBinding number(std::string_view key, double& (*field)(P&)) {
  return {.key = key, .number = field};
}
AgentParamBinding integer(std::string_view key, int& (*field)(P&)) {
  return {.key = key, .integer = field};
}
AgentParamBinding flag(std::string_view key, bool& (*field)(P&)) {
  return {.key = key, .flag = field};
}
AgentParamBinding choice(std::string_view key, void (*set)(P&, std::string_view),
                         std::string_view (*get)(const P&)) {
  return {.key = key, .set_text = set, .text = get};
}

}  // namespace agent_keys

std::span<const AgentParamBinding> agent_param_bindings() {
  using namespace agent_keys;
  static const std::vector<AgentParamBinding> table = {
      number("agents.rates.worldmodel_hz", [](P& p) -> double& { return p.rates.worldmodel_hz; }),
      number("agents.rates.strategy_hz", [](P& p) -> double& { return p.rates.strategy_hz; }),
      number("agents.rates.evaluation_hz", [](P& p) -> double& { return p.rates.evaluation_hz; }),
      choice(
          "agents.rates.deliberation",
          [](P& p, std::string_view v) {
            p.rates.deliberation =
                v == "on_events" ? Deliberation::OnEvents : Deliberation::EveryTick;
          },
          [](const P& p) -> std::string_view { return agents::to_string(p.rates.deliberation); }),
      number("agents.model.bdf", [](P& p) -> double& { return p.model.bdf; }),
      number("agents.model.e_n", [](P& p) -> double& { return p.model.e_n; }),
      number("agents.model.e_t", [](P& p) -> double& { return p.model.e_t; }),
      number("agents.model.gravity", [](P& p) -> double& { return p.model.gravity; }),
      number("agents.model.floor_restitution",
             [](P& p) -> double& { return p.model.floor_restitution; }),
      choice(
          "agents.model.impact",
          [](P& p, std::string_view v) {
            p.model.impact = v == "rigid" ? ImpactBelief::Rigid : ImpactBelief::Thesis;
          },
          [](const P& p) -> std::string_view {
            return p.model.impact == ImpactBelief::Rigid ? "rigid" : "thesis";
          }),
      number("agents.robot.max_speed", [](P& p) -> double& { return p.robot.max_speed; }),
      number("agents.robot.max_accel", [](P& p) -> double& { return p.robot.max_accel; }),
      number("agents.robot.max_omega", [](P& p) -> double& { return p.robot.max_omega; }),
      number("agents.robot.max_alpha", [](P& p) -> double& { return p.robot.max_alpha; }),
      number("agents.robot.with_ball_forward",
             [](P& p) -> double& { return p.robot.with_ball_forward; }),
      number("agents.robot.with_ball_sideways",
             [](P& p) -> double& { return p.robot.with_ball_sideways; }),
      number("agents.robot.with_ball_omega",
             [](P& p) -> double& { return p.robot.with_ball_omega; }),
      number("agents.robot.radius", [](P& p) -> double& { return p.robot.radius; }),
      number("agents.robot.front_offset", [](P& p) -> double& { return p.robot.front_offset; }),
      number("agents.robot.ball_radius", [](P& p) -> double& { return p.robot.ball_radius; }),
      number("agents.robot.max_kick_speed", [](P& p) -> double& { return p.robot.max_kick_speed; }),
      number("agents.robot.height", [](P& p) -> double& { return p.robot.height; }),
      number("agents.robot.max_lob_speed", [](P& p) -> double& { return p.robot.max_lob_speed; }),
      number("agents.worldmodel.ball_sigma_a",
             [](P& p) -> double& { return p.worldmodel.ball_sigma_a; }),
      number("agents.worldmodel.ball_sigma_b",
             [](P& p) -> double& { return p.worldmodel.ball_sigma_b; }),
      number("agents.worldmodel.ball_sigma_c",
             [](P& p) -> double& { return p.worldmodel.ball_sigma_c; }),
      number("agents.worldmodel.ball_accel_sigma",
             [](P& p) -> double& { return p.worldmodel.ball_accel_sigma; }),
      number("agents.worldmodel.ball_init_speed_sigma",
             [](P& p) -> double& { return p.worldmodel.ball_init_speed_sigma; }),
      number("agents.worldmodel.ball_gate_sigmas",
             [](P& p) -> double& { return p.worldmodel.ball_gate_sigmas; }),
      number("agents.worldmodel.ball_lost_timeout",
             [](P& p) -> double& { return p.worldmodel.ball_lost_timeout; }),
      number("agents.worldmodel.robot_smoothing",
             [](P& p) -> double& { return p.worldmodel.robot_smoothing; }),
      number("agents.worldmodel.robot_timeout",
             [](P& p) -> double& { return p.worldmodel.robot_timeout; }),
      number("agents.worldmodel.packet_loss",
             [](P& p) -> double& { return p.worldmodel.packet_loss; }),
      number("agents.worldmodel.intercept_radius",
             [](P& p) -> double& { return p.worldmodel.intercept_radius; }),
      number("agents.worldmodel.intercept_rel_speed",
             [](P& p) -> double& { return p.worldmodel.intercept_rel_speed; }),
      flag("agents.worldmodel.bdf_estimate.use",
           [](P& p) -> bool& { return p.worldmodel.bdf_estimate_use; }),
      number("agents.worldmodel.bdf_estimate.window",
             [](P& p) -> double& { return p.worldmodel.bdf_estimate_window; }),
      number("agents.worldmodel.bdf_estimate.min_speed",
             [](P& p) -> double& { return p.worldmodel.bdf_estimate_min_speed; }),
      number("agents.worldmodel.bdf_estimate.clearance",
             [](P& p) -> double& { return p.worldmodel.bdf_estimate_clearance; }),
      integer("agents.roles.goalkeeper_id", [](P& p) -> int& { return p.roles.goalkeeper_id; }),
      number("agents.roles.attacker_hysteresis",
             [](P& p) -> double& { return p.roles.attacker_hysteresis; }),
      number("agents.roles.keep_bonus", [](P& p) -> double& { return p.roles.keep_bonus; }),
      number("agents.roles.min_dwell", [](P& p) -> double& { return p.roles.min_dwell; }),
      number("agents.roles.action_hold", [](P& p) -> double& { return p.roles.action_hold; }),
      integer("agents.roles.stand_in_keeper_min",
              [](P& p) -> int& { return p.roles.stand_in_keeper_min; }),
      number("agents.push.ranking.dist.lambda_max",
             [](P& p) -> double& { return p.push.dist.lambda_max; }),
      number("agents.push.ranking.dist.zero_at",
             [](P& p) -> double& { return p.push.dist.zero_at; }),
      number("agents.push.ranking.push_angle.lambda_max",
             [](P& p) -> double& { return p.push.push_angle.lambda_max; }),
      number("agents.push.ranking.push_angle.zero_at",
             [](P& p) -> double& { return p.push.push_angle.zero_at; }),
      number("agents.push.ranking.orientation.lambda_max",
             [](P& p) -> double& { return p.push.orientation.lambda_max; }),
      number("agents.push.ranking.orientation.zero_at",
             [](P& p) -> double& { return p.push.orientation.zero_at; }),
      number("agents.push.ranking.keeper.lambda_max",
             [](P& p) -> double& { return p.push.keeper.lambda_max; }),
      number("agents.push.ranking.keeper.zero_at",
             [](P& p) -> double& { return p.push.keeper.zero_at; }),
      number("agents.push.zone.goal_half_width",
             [](P& p) -> double& { return p.push.zone_goal_half_width; }),
      number("agents.push.zone.far_half_width",
             [](P& p) -> double& { return p.push.zone_far_half_width; }),
      number("agents.push.zone.depth", [](P& p) -> double& { return p.push.zone_depth; }),
      number("agents.push.min_shooter_pusher_dist",
             [](P& p) -> double& { return p.push.min_shooter_pusher_dist; }),
      number("agents.push.max_pusher_speed",
             [](P& p) -> double& { return p.push.max_pusher_speed; }),
      number("agents.push.accuracy_offset", [](P& p) -> double& { return p.push.accuracy_offset; }),
      number("agents.push.accuracy_distance",
             [](P& p) -> double& { return p.push.accuracy_distance; }),
      integer("agents.push.poi_count", [](P& p) -> int& { return p.push.poi_count; }),
      number("agents.push.poi_min_dist", [](P& p) -> double& { return p.push.poi_min_dist; }),
      number("agents.push.poi_max_dist", [](P& p) -> double& { return p.push.poi_max_dist; }),
      number("agents.push.arrival_speed", [](P& p) -> double& { return p.push.arrival_speed; }),
      number("agents.push.target_behind", [](P& p) -> double& { return p.push.target_behind; }),
      number("agents.push.dynamic_push_speed",
             [](P& p) -> double& { return p.push.dynamic_push_speed; }),
      number("agents.push.finished_margin", [](P& p) -> double& { return p.push.finished_margin; }),
      number("agents.push.track_vel_sigma", [](P& p) -> double& { return p.push.track_vel_sigma; }),
      number("agents.push.target_inset", [](P& p) -> double& { return p.push.target_inset; }),
      number("agents.push.ready_dist", [](P& p) -> double& { return p.push.ready_dist; }),
      choice(
          "agents.push.pass_prediction",
          [](P& p, std::string_view v) { p.push.predict_from_kick_heading = v == "kick_heading"; },
          [](const P& p) -> std::string_view {
            return p.push.predict_from_kick_heading ? "kick_heading" : "plan";
          }),
      number("agents.push.ready_angle", [](P& p) -> double& { return p.push.ready_angle; }),
      number("agents.push.ready_timeout", [](P& p) -> double& { return p.push.ready_timeout; }),
      flag("agents.push.keeper_aim", [](P& p) -> bool& { return p.push.keeper_aim; }),
      number("agents.push.keeper_reach", [](P& p) -> double& { return p.push.keeper_reach; }),
      number("agents.push.keeper_reaction", [](P& p) -> double& { return p.push.keeper_reaction; }),
      number("agents.push.keeper_aim_inset",
             [](P& p) -> double& { return p.push.keeper_aim_inset; }),
      integer("agents.push.keeper_aim_samples",
              [](P& p) -> int& { return p.push.keeper_aim_samples; }),
      number("agents.push.keeper_aim_hysteresis",
             [](P& p) -> double& { return p.push.keeper_aim_hysteresis; }),
      flag("agents.push.run_up", [](P& p) -> bool& { return p.push.run_up; }),
      number("agents.skill_selector.weights.shoot",
             [](P& p) -> double& { return p.skill_selector.weights[0]; }),
      number("agents.skill_selector.weights.pass",
             [](P& p) -> double& { return p.skill_selector.weights[1]; }),
      number("agents.skill_selector.weights.dribble",
             [](P& p) -> double& { return p.skill_selector.weights[2]; }),
      number("agents.skill_selector.weights.lob",
             [](P& p) -> double& { return p.skill_selector.weights[3]; }),
      number("agents.skill_selector.weights.push",
             [](P& p) -> double& { return p.skill_selector.weights[4]; }),
      number("agents.skill_selector.weights.receive",
             [](P& p) -> double& { return p.skill_selector.weights[5]; }),
      number("agents.skill_selector.hysteresis",
             [](P& p) -> double& { return p.skill_selector.hysteresis; }),
      number("agents.skill_selector.shoot_dist.lambda_max",
             [](P& p) -> double& { return p.skill_selector.shoot_dist.lambda_max; }),
      number("agents.skill_selector.shoot_dist.zero_at",
             [](P& p) -> double& { return p.skill_selector.shoot_dist.zero_at; }),
      number("agents.skill_selector.shoot_open_max",
             [](P& p) -> double& { return p.skill_selector.shoot_open_max; }),
      integer("agents.skill_selector.goal_samples",
              [](P& p) -> int& { return p.skill_selector.goal_samples; }),
      number("agents.skill_selector.pass_dist.lambda_max",
             [](P& p) -> double& { return p.skill_selector.pass_dist.lambda_max; }),
      number("agents.skill_selector.pass_dist.zero_at",
             [](P& p) -> double& { return p.skill_selector.pass_dist.zero_at; }),
      number("agents.skill_selector.pass_receiver_weight",
             [](P& p) -> double& { return p.skill_selector.pass_receiver_weight; }),
      number("agents.skill_selector.pass_min_dist",
             [](P& p) -> double& { return p.skill_selector.pass_min_dist; }),
      number("agents.skill_selector.pass_pressure_time",
             [](P& p) -> double& { return p.skill_selector.pass_pressure_time; }),
      number("agents.skill_selector.dribble_max",
             [](P& p) -> double& { return p.skill_selector.dribble_max; }),
      number("agents.skill_selector.dribble_free_dist",
             [](P& p) -> double& { return p.skill_selector.dribble_free_dist; }),
      number("agents.skill_selector.dribble_limit",
             [](P& p) -> double& { return p.skill_selector.dribble_limit; }),
      number("agents.skill_selector.lob_dist.lambda_max",
             [](P& p) -> double& { return p.skill_selector.lob_dist.lambda_max; }),
      number("agents.skill_selector.lob_dist.zero_at",
             [](P& p) -> double& { return p.skill_selector.lob_dist.zero_at; }),
      number("agents.skill_selector.lob_ideal_dist",
             [](P& p) -> double& { return p.skill_selector.lob_ideal_dist; }),
      number("agents.skill_selector.lob_pass_factor",
             [](P& p) -> double& { return p.skill_selector.lob_pass_factor; }),
      number("agents.skill_selector.lob_blocked_max",
             [](P& p) -> double& { return p.skill_selector.lob_blocked_max; }),
      number("agents.skill_selector.receive_offset.lambda_max",
             [](P& p) -> double& { return p.skill_selector.receive_offset.lambda_max; }),
      number("agents.skill_selector.receive_offset.zero_at",
             [](P& p) -> double& { return p.skill_selector.receive_offset.zero_at; }),
      number("agents.skill_selector.receive_speed.lambda_max",
             [](P& p) -> double& { return p.skill_selector.receive_speed.lambda_max; }),
      number("agents.skill_selector.receive_speed.zero_at",
             [](P& p) -> double& { return p.skill_selector.receive_speed.zero_at; }),
      choice(
          "agents.skill_selector.corner_model",
          [](P& p, std::string_view v) { p.skill_selector.corner_model = std::string(v); },
          [](const P& p) -> std::string_view { return p.skill_selector.corner_model; }),
      number("agents.kick.shoot_speed", [](P& p) -> double& { return p.kick.shoot_speed; }),
      number("agents.kick.pass_speed_min", [](P& p) -> double& { return p.kick.pass_speed_min; }),
      number("agents.kick.pass_speed_max", [](P& p) -> double& { return p.kick.pass_speed_max; }),
      number("agents.kick.pass_arrival_speed",
             [](P& p) -> double& { return p.kick.pass_arrival_speed; }),
      number("agents.kick.lob_speed", [](P& p) -> double& { return p.kick.lob_speed; }),
      number("agents.kick.lob_angle", [](P& p) -> double& { return p.kick.lob_angle; }),
      number("agents.kick.lob_pass_angle", [](P& p) -> double& { return p.kick.lob_pass_angle; }),
      number("agents.kick.lob_pass_clearance",
             [](P& p) -> double& { return p.kick.lob_pass_clearance; }),
      number("agents.kick.lob_pass_catch_margin",
             [](P& p) -> double& { return p.kick.lob_pass_catch_margin; }),
      number("agents.kick.aim_tolerance", [](P& p) -> double& { return p.kick.aim_tolerance; }),
      number("agents.kick.push_aim_tolerance",
             [](P& p) -> double& { return p.kick.push_aim_tolerance; }),
      number("agents.kick.push_aim_omega", [](P& p) -> double& { return p.kick.push_aim_omega; }),
      number("agents.kick.hold_still_budget",
             [](P& p) -> double& { return p.kick.hold_still_budget; }),
      number("agents.kick.hold_still_speed",
             [](P& p) -> double& { return p.kick.hold_still_speed; }),
      number("agents.kick.hold_still_omega",
             [](P& p) -> double& { return p.kick.hold_still_omega; }),
      number("agents.kick.detect_speed", [](P& p) -> double& { return p.kick.detect_speed; }),
      number("agents.kick.track_vel_sigma", [](P& p) -> double& { return p.kick.track_vel_sigma; }),
      number("agents.kick.reach", [](P& p) -> double& { return p.kick.reach; }),
      number("agents.kick.approach_dist", [](P& p) -> double& { return p.kick.approach_dist; }),
      number("agents.kick.confirm_time", [](P& p) -> double& { return p.kick.confirm_time; }),
      choice(
          "agents.motion.planner",
          [](P& p, std::string_view v) {
            p.motion.planner = v == "time_velocity" ? MotionPlanner::TimeVelocity
                                                    : MotionPlanner::VelocityLimiting;
          },
          [](const P& p) -> std::string_view {
            return p.motion.planner == MotionPlanner::TimeVelocity ? "time_velocity"
                                                                   : "velocity_limiting";
          }),
      number("agents.motion.position_gain", [](P& p) -> double& { return p.motion.position_gain; }),
      number("agents.motion.heading_gain", [](P& p) -> double& { return p.motion.heading_gain; }),
      number("agents.motion.arrive_tolerance",
             [](P& p) -> double& { return p.motion.arrive_tolerance; }),
      number("agents.motion.obstacle_clearance",
             [](P& p) -> double& { return p.motion.obstacle_clearance; }),
      number("agents.motion.field_margin", [](P& p) -> double& { return p.motion.field_margin; }),
      number("agents.motion.contact_gap", [](P& p) -> double& { return p.motion.contact_gap; }),
      number("agents.motion.goal_area_margin",
             [](P& p) -> double& { return p.motion.goal_area_margin; }),
      number("agents.motion.detour_widen", [](P& p) -> double& { return p.motion.detour_widen; }),
      number("agents.motion.zone_edge", [](P& p) -> double& { return p.motion.zone_edge; }),
      number("agents.motion.escape_step", [](P& p) -> double& { return p.motion.escape_step; }),
      number("agents.goalkeeper.line_depth",
             [](P& p) -> double& { return p.goalkeeper.line_depth; }),
      number("agents.goalkeeper.cover_fraction",
             [](P& p) -> double& { return p.goalkeeper.cover_fraction; }),
      number("agents.goalkeeper.shot_min_speed",
             [](P& p) -> double& { return p.goalkeeper.shot_min_speed; }),
      number("agents.defence.block_dist", [](P& p) -> double& { return p.defence.block_dist; }),
      number("agents.defence.mark_dist", [](P& p) -> double& { return p.defence.mark_dist; }),
      number("agents.defence.mark_zone", [](P& p) -> double& { return p.defence.mark_zone; }),
      choice(
          "agents.defence.set_piece_marking",
          [](P& p, std::string_view v) { p.defence.set_piece_man_marking = v == "man"; },
          [](const P& p) -> std::string_view {
            return p.defence.set_piece_man_marking ? "man" : "zone";
          }),
      number("agents.defence.area_margin", [](P& p) -> double& { return p.defence.area_margin; }),
      number("agents.defence.area_settle", [](P& p) -> double& { return p.defence.area_settle; }),
      number("agents.set_play.distance_margin",
             [](P& p) -> double& { return p.set_play.distance_margin; }),
      number("agents.set_play.opponent_distance",
             [](P& p) -> double& { return p.set_play.opponent_distance; }),
      number("agents.set_play.teammate_distance",
             [](P& p) -> double& { return p.set_play.teammate_distance; }),
      number("agents.set_play.dropped_ball_distance",
             [](P& p) -> double& { return p.set_play.dropped_ball_distance; }),
      number("agents.set_play.in_play_distance",
             [](P& p) -> double& { return p.set_play.in_play_distance; }),
      number("agents.set_play.in_play_sigmas",
             [](P& p) -> double& { return p.set_play.in_play_sigmas; }),
      number("agents.set_play.kick_limit", [](P& p) -> double& { return p.set_play.kick_limit; }),
      number("agents.set_play.taker_wait", [](P& p) -> double& { return p.set_play.taker_wait; }),
      number("agents.set_play.corner_receiver_dist",
             [](P& p) -> double& { return p.set_play.corner_receiver_dist; }),
      number("agents.set_play.corner_receiver_x",
             [](P& p) -> double& { return p.set_play.corner_receiver_x; }),
      number("agents.set_play.corner_spot_search",
             [](P& p) -> double& { return p.set_play.corner_spot_search; }),
      number("agents.set_play.corner_lane_clearance",
             [](P& p) -> double& { return p.set_play.corner_lane_clearance; }),
      number("agents.set_play.corner_lane_closed_fraction",
             [](P& p) -> double& { return p.set_play.corner_lane_closed_fraction; }),
      number("agents.set_play.corner_spot_grid",
             [](P& p) -> double& { return p.set_play.corner_spot_grid; }),
      number("agents.set_play.corner_spot_drift_cost",
             [](P& p) -> double& { return p.set_play.corner_spot_drift_cost; }),
      number("agents.set_play.corner_push_drift_cost",
             [](P& p) -> double& { return p.set_play.corner_push_drift_cost; }),
      number("agents.set_play.corner_spot_keep_bonus",
             [](P& p) -> double& { return p.set_play.corner_spot_keep_bonus; }),
      flag("agents.set_play.corner_push_forecast",
           [](P& p) -> bool& { return p.set_play.corner_push_forecast; }),
      choice(
          "agents.set_play.corner_decide",
          [](P& p, std::string_view v) {
            p.set_play.corner_decide =
                v == "setup" ? agents::CornerDecide::Setup : agents::CornerDecide::Taker;
          },
          [](const P& p) -> std::string_view {
            return agents::to_string(p.set_play.corner_decide);
          }),
      number("agents.set_play.corner_decide_delay",
             [](P& p) -> double& { return p.set_play.corner_decide_delay; }),
      number("agents.set_play.defender_reaction",
             [](P& p) -> double& { return p.set_play.defender_reaction; }),
      number("agents.set_play.retouch_lock",
             [](P& p) -> double& { return p.set_play.retouch_lock; }),
      number("agents.set_play.fallback_scale",
             [](P& p) -> double& { return p.set_play.fallback_scale; }),
      number("agents.set_play.pass_floor", [](P& p) -> double& { return p.set_play.pass_floor; }),
      number("agents.mufield.goal_weight", [](P& p) -> double& { return p.mufield.goal_weight; }),
      number("agents.mufield.goal_zero_at", [](P& p) -> double& { return p.mufield.goal_zero_at; }),
      number("agents.mufield.opponent_weight",
             [](P& p) -> double& { return p.mufield.opponent_weight; }),
      number("agents.mufield.opponent_sigma",
             [](P& p) -> double& { return p.mufield.opponent_sigma; }),
      number("agents.mufield.sight_weight", [](P& p) -> double& { return p.mufield.sight_weight; }),
      number("agents.mufield.goal_sight_weight",
             [](P& p) -> double& { return p.mufield.goal_sight_weight; }),
      number("agents.mufield.ball_dist_min",
             [](P& p) -> double& { return p.mufield.ball_dist_min; }),
      number("agents.mufield.ball_dist_weight",
             [](P& p) -> double& { return p.mufield.ball_dist_weight; }),
      number("agents.mufield.shot_lane_weight",
             [](P& p) -> double& { return p.mufield.shot_lane_weight; }),
      number("agents.mufield.shot_lane_width",
             [](P& p) -> double& { return p.mufield.shot_lane_width; }),
      integer("agents.mufield.grid_nx", [](P& p) -> int& { return p.mufield.grid_nx; }),
      integer("agents.mufield.grid_ny", [](P& p) -> int& { return p.mufield.grid_ny; }),
      flag("agents.handling.first_time_shot",
           [](P& p) -> bool& { return p.handling.first_time_shot; }),
      number("agents.handling.first_time_angle.lambda_max",
             [](P& p) -> double& { return p.handling.first_time_angle.lambda_max; }),
      number("agents.handling.first_time_angle.zero_at",
             [](P& p) -> double& { return p.handling.first_time_angle.zero_at; }),
      number("agents.handling.first_time_min",
             [](P& p) -> double& { return p.handling.first_time_min; }),
      flag("agents.handling.turn_away", [](P& p) -> bool& { return p.handling.turn_away; }),
      number("agents.handling.turn_away_dist.lambda_max",
             [](P& p) -> double& { return p.handling.turn_away_dist.lambda_max; }),
      number("agents.handling.turn_away_dist.zero_at",
             [](P& p) -> double& { return p.handling.turn_away_dist.zero_at; }),
      number("agents.handling.turn_away_step",
             [](P& p) -> double& { return p.handling.turn_away_step; }),
  };
  return table;
}

void check_push_maxima(const Config& c, const std::string& where) {
  // (3.3): the push ranking's maxima sum to at most 1 (the keeper partial's with them).
  double sum = 0.0;
  for (const char* m : {"dist", "push_angle", "orientation", "keeper"})
    sum += c.number(std::string("agents.push.ranking.") + m + ".lambda_max");
  if (sum > 1.0 + 1e-9)
    throw InputError((where.empty() ? "" : where + ": ") +
                     "agents.push.ranking.*.lambda_max: the maxima sum to " + std::to_string(sum) +
                     ", expected at most 1 (thesis (3.3))");
}

agents::AgentParams agent_params(const Config& c) {
  agents::AgentParams p;
  apply_bindings(agent_param_bindings(), c, p);
  // The housing the agents believe in is the engine's robot housing (it has no configuration
  // key of its own: the engine builds its bodies from engine::kHousingOutline).
  static_assert(engine::kHousingFaces == agents::kHousingVertices);
  for (int i = 0; i < agents::kHousingVertices; ++i)
    p.robot.housing[i] = {engine::kHousingOutline[i].x, engine::kHousingOutline[i].y};
  check_push_maxima(c, "");
  check_config_rules(c, "");  // the relations between two keys (the schema's "rules")
  if (!p.skill_selector.corner_model.empty())
    p.skill_selector.corner_model_fit =
        load_corner_model(p.skill_selector.corner_model, kCornerModelKey).model;
  return p;
}

}  // namespace mslsim
