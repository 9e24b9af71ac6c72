// The agents' parameters (docs/design.md §5): plain values, filled from the configuration in one
// place (matches/config/agent_params.cpp, keys agents.*). The agents never parse configuration and
// contain no tunable literals; every number here has a schema entry in matches/config/agents.json.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <string_view>

namespace mslsim::agents {

struct CornerModel;  // agents/corner_model.h

// The time of an event that never happened (s): every clock "since" it has run forever.
inline constexpr double kLongAgo = -std::numeric_limits<double>::infinity();

// ---- names shared by the log, the decisions and the configuration --------------------------

// The six roles of the thesis §2.2.2.1 (docs/design.md §5 log names).
enum class Role : std::uint8_t {
  Goalkeeper,
  AttackerMain,
  AttackerAssist,
  DefenderMain,
  DefenderAssist,
  DefenderAssist2,
};
inline constexpr int kRoleCount = 6;
constexpr std::string_view to_string(Role r) {
  switch (r) {
    case Role::Goalkeeper: return "goalkeeper";
    case Role::AttackerMain: return "attacker_main";
    case Role::AttackerAssist: return "attacker_assist";
    case Role::DefenderMain: return "defender_main";
    case Role::DefenderAssist: return "defender_assist";
    case Role::DefenderAssist2: return "defender_assist_2";
  }
  return "?";
}

// The candidate skills of the attacker main's skill selector (thesis §2.2.2.1). The names are
// the keys agents.skill_selector.weights.<name>.
enum class Skill : std::uint8_t { Shoot, Pass, Dribble, Lob, Push, Receive };
inline constexpr int kSkillCount = 6;
constexpr std::string_view to_string(Skill s) {
  switch (s) {
    case Skill::Shoot: return "shoot";
    case Skill::Pass: return "pass";
    case Skill::Dribble: return "dribble";
    case Skill::Lob: return "lob";
    case Skill::Push: return "push";
    case Skill::Receive: return "receive";
  }
  return "?";
}
using SkillValues = std::array<double, kSkillCount>;

// Which impact model the agents believe in (docs/design.md §4): (3.14) as printed, or rigid-body.
enum class ImpactBelief : std::uint8_t { Thesis, Rigid };
// How the pusher reaches the POI: velocity limiting (4.16) as the thesis did, or the §6.2
// time-and-velocity planner.
enum class MotionPlanner : std::uint8_t { VelocityLimiting, TimeVelocity };
// How the corner play is chosen (the corner benchmark's strategies).
enum class CornerStrategy : std::uint8_t { Auto, Push, Handle };
// When an own corner's play (push or ball handling) is decided: before START, each
// play then positioning in its own way (setup), or at the taker's first ranking after START,
// both plays having positioned alike (taker).
enum class CornerDecide : std::uint8_t { Setup, Taker };
constexpr std::string_view to_string(CornerDecide d) {
  return d == CornerDecide::Setup ? "setup" : "taker";
}
constexpr std::string_view to_string(CornerStrategy s) {
  switch (s) {
    case CornerStrategy::Auto: return "auto";
    case CornerStrategy::Push: return "push";
    case CornerStrategy::Handle: return "handle";
  }
  return "?";
}

// The robot housing's outline in the robot frame (x forward to the mouth, y left), counter-
// clockwise, m: face i runs from vertex i to vertex i + 1, face 0 is the front face with the mouth.
inline constexpr int kHousingVertices = 10;
using HousingOutline = std::array<std::array<double, 2>, kHousingVertices>;

// ---- parameter groups -----------------------------------------------------------------------

// agents.rates.deliberation: when the deliberative layer (worldmodel .. actions) runs between
// the strategy ticks' cap: at every one, or only on new information (agents/deliberation.h).
enum class Deliberation : std::uint8_t { EveryTick, OnEvents };
constexpr std::string_view to_string(Deliberation d) {
  return d == Deliberation::EveryTick ? "every_tick" : "on_events";
}

// agents.rates.*: how often each layer runs (thesis §2.2.1: vision 68 Hz from the engine,
// worldmodel 10 Hz, motion 1 kHz).
struct RateParams {
  double worldmodel_hz = 10.0;  // team sharing
  double strategy_hz =
      1000.0;  // worldmodel .. actions (capped by the match tick); motion runs every tick
  double evaluation_hz = 10.0;  // expensive evaluations: mu-fields, rankings (cached between)
  Deliberation deliberation = Deliberation::EveryTick;  // docs/design.md §1
};

// agents.model.*: the agents' physical beliefs (may differ from the engine's truth).
struct ModelParams {
  double bdf = -0.6;                // ball deceleration factor, m/s^2, < 0 (thesis §3.3.2.2)
  double e_n = 0.71;                // normal COR (thesis §3.3.2.3)
  double e_t = 0.8;                 // tangential COR
  double gravity = 9.81;            // m/s^2, on a lobbed ball
  double floor_restitution = 0.65;  // a lobbed ball's bounces, vertical
  ImpactBelief impact = ImpactBelief::Thesis;
};

// agents.robot.*: what the agents believe about their own robots (planning limits, geometry).
struct RobotBelief {
  double max_speed = 5.0;           // m/s
  double max_accel = 2.5;           // m/s^2
  double max_omega = 6.0;           // rad/s
  double max_alpha = 5.0;           // rad/s^2
  double with_ball_forward = 1.5;   // m/s while holding the ball
  double with_ball_sideways = 0.5;  // m/s
  double with_ball_omega = 2.5;     // rad/s
  double radius = 0.3;              // circumscribed radius of the housing, m
  double front_offset = 0.258;      // centre to the front face (mouth / push surface), m
  double ball_radius = 0.11;        // m
  double max_kick_speed = 10.0;     // m/s
  double height = 0.8;              // m: a lob must fly higher over a robot
  double max_lob_speed = 9.5;       // m/s
  // The housing (docs/design.md §3, the Falcons robot model): the engine's, set by the
  // configuration layer (matches/config/agent_params.cpp), which these defaults equal.
  HousingOutline housing{{{0.258, -0.066},
                          {0.258, 0.066},
                          {0.216, 0.177},
                          {0.074, 0.259},
                          {-0.110, 0.227},
                          {-0.259, 0.150},
                          {-0.259, -0.150},
                          {-0.110, -0.227},
                          {0.074, -0.259},
                          {0.216, -0.177}}};
};

// agents.worldmodel.*: the ball filter, robot tracking, team sharing, the BDF estimate.
struct WorldModelParams {
  double ball_sigma_a = 0.01;  // believed ball noise sigma(d) = a d^2 + b d + c, m
  double ball_sigma_b = -0.01;
  double ball_sigma_c = 0.039;
  double ball_accel_sigma = 0.5;        // process noise (unmodelled acceleration), m/s^2
  double ball_init_speed_sigma = 10.0;  // velocity uncertainty of a new or kicked ball, m/s
  double ball_gate_sigmas = 5.0;        // innovation above this many sigmas: a kick or a bounce
  double ball_lost_timeout = 0.5;       // s without a sighting before the own estimate is stale
  double robot_smoothing = 0.3;         // 0..1, weight of a new robot sighting in its velocity
  double robot_timeout = 1.0;           // s before an unseen robot is forgotten
  double packet_loss = 0.05;            // probability a shared packet is lost
  double intercept_radius = 0.45;    // ball this close to an opponent's centre: controlled by it, m
  double intercept_rel_speed = 1.0;  // m/s; ball slower than this relative to it: intercepted
  bool bdf_estimate_use = false;     // use the online BDF estimate instead of the belief
  double bdf_estimate_window = 1.0;  // s of free rolling needed for one estimate
  double bdf_estimate_min_speed = 0.3;  // m/s; slower rolling is ignored
  double bdf_estimate_clearance = 0.6;  // m; rolling closer than this to a robot is ignored
};

// agents.roles.*: dynamic role assignment with hysteresis.
struct RoleParams {
  int goalkeeper_id = 1;             // the robot that keeps goal while it is in play
  double attacker_hysteresis = 0.3;  // s: a challenger must reach the ball this much sooner
  double keep_bonus = 0.5;           // m: cost reduction of keeping one's current role
  double min_dwell = 0.5;  // s: a role won by time to the ball or by the matching is kept this long
  double action_hold =
      0.1;  // s: a receive or a keeper save goes on this long after its test last held
  int stand_in_keeper_min = 3;  // a stand-in goalkeeper only while at least this many robots play
};

// The partial ranking (3.2): lambda(x) = min(lambda_max, max(0, lambda_max (1 - x / zero_at))).
struct PartialRankingParams {
  double lambda_max = 0.0;
  double zero_at = 0.0;
};

// agents.push.*: the push of thesis chapter 3, both sides.
struct PushParams {
  PartialRankingParams dist{0.4, 8.0};            // POI to target distance, m
  PartialRankingParams push_angle{0.3, 2.0};      // |phi_push|, rad
  PartialRankingParams orientation{0.3, 3.1416};  // |phi_orient|, rad
  PartialRankingParams keeper{0.0, 1.0};  // the keeper's overlap on the pushed ball's path, m
  double zone_goal_half_width = 2.5;      // m, half width of the pusher trapezium at the goal line
  double zone_far_half_width = 5.0;       // m, half width at its far side
  double zone_depth = 6.5;                // m from the goal line into the field
  double min_shooter_pusher_dist = 2.0;   // m, before the shot
  double max_pusher_speed = 0.5;          // m/s, before the shot
  double accuracy_offset = 0.14;          // m: the push's average offset (thesis §5.1: 0.14) ...
  double accuracy_distance = 3.0;   // m: ... at this distance; gives the trapezium expansion (3.26)
  int poi_count = 12;               // candidate POIs on the pusher-target line (push mu-field)
  double poi_min_dist = 1.2;        // m: the nearest candidate's distance from the pusher ...
  double poi_max_dist = 1.2;        // m: ... and the farthest (thesis §5.1 fixes D_s = 1.2 m)
  double arrival_speed = 8.0;       // m/s the pass should still have at the POI
  double target_behind = 0.5;       // m: velocity limiting target projected behind the POI (§4.4)
  double dynamic_push_speed = 4.0;  // m/s wanted after a dynamic push (time-velocity planner)
  double finished_margin = 0.05;    // m added to (robot radius + ball diameter), §3.3.2.1 cond. 4
  double track_vel_sigma = 0.4;     // m/s: the pass is tracked once its velocity is this certain
  double target_inset = 0.3;        // m: the goal target stays this far inside a post
  double ready_dist = 0.2;          // m: the pusher is in its pre-orientation pose within this ...
  double ready_angle = 0.1;         // rad: ... and this
  double ready_timeout = 4.0;       // s after START the shooter waits at most for the pusher
  bool predict_from_kick_heading =
      false;  // until tracked, the pass runs along the kicker's heading (else the plan)
  // The aim past the keeper (agents/keeper_aim.h): off = the middle of the open goal (the thesis').
  bool keeper_aim = false;
  double keeper_reach =
      0.41;  // m: the keeper stops a ball this near its centre (housing + ball radius)
  double keeper_reaction = 0.2;         // s after the push before the keeper answers it
  double keeper_aim_inset = 0.1;        // m: the aimed points stay this far inside a post
  int keeper_aim_samples = 17;          // candidate points across the goal mouth
  double keeper_aim_hysteresis = 0.05;  // m of margin a new aim must gain over the kept one
  // The run-up (agents/run_up.h): where a dynamic push gains, pre-orient back from the push pose.
  bool run_up = false;
};

// agents.handling.*: the reception's own options (agents/first_time_shot.h, agents/turn_away.h).
struct HandlingParams {
  bool first_time_shot = false;  // kick the arriving pass on when the reception faces the goal
  PartialRankingParams first_time_angle{
      1.0, 1.0};                // |angle| between the ball's coming and the aim, rad (3.2)
  double first_time_min = 0.3;  // the first-time ranking (x open fraction) must exceed this
  bool turn_away = false;  // the turn to the shot swings the ball away from the nearest blocker
  PartialRankingParams turn_away_dist{1.0, 2.0};  // the blocker's distance from the ball, m (3.2)
  double turn_away_step = 1.0;  // rad: the heading commanded ahead of the robot on the way round
};

// agents.skill_selector.*: rankings x weights, hysteresis (thesis §2.2.2.1). The thesis gives
// only the push ranking; the others are sums of partial rankings (3.2) over our measures.
struct SkillSelectorParams {
  SkillValues weights{1.0, 1.0, 1.0, 1.0, 0.5, 1.0};  // index = Skill
  double hysteresis = 0.1;
  PartialRankingParams shoot_dist{0.5, 9.0};  // ball to goal distance, m
  double shoot_open_max = 0.5;                // ranking for a fully open goal mouth
  int goal_samples = 9;                       // points across the goal mouth for the open fraction
  PartialRankingParams pass_dist{0.3, 12.0};  // pass length, m
  double pass_receiver_weight = 0.6;          // x the receiver's shoot ranking
  double pass_min_dist = 1.5;                 // m: a shorter pass is no pass
  double pass_pressure_time =
      1.0;                   // s of spare time a receiver needs for the full pass ranking (0 = off)
  double dribble_max = 0.3;  // ranking with free space ahead
  double dribble_free_dist = 2.0;  // m of free space ahead for the full dribble ranking
  double dribble_limit = 2.5;      // m: stop dribbling this far from where the ball was caught
  PartialRankingParams lob_dist{0.5, 3.0};  // |distance to goal - lob_ideal_dist|, m
  double lob_ideal_dist = 5.0;              // m
  double lob_pass_factor =
      0.6;  // a lob pass ranks this fraction of the flat pass (flat lane blocked)
  double lob_blocked_max = 0.4;  // x (1 - open fraction): a lob helps when the shot is blocked
  PartialRankingParams receive_offset{0.6, 1.5};  // ball path's distance from the receiver, m
  PartialRankingParams receive_speed{0.4, 7.0};   // ball speed relative to the receiver, m/s
  // A learned corner selector's file (agents/corner_model.h), "" none; the model itself, read
  // from it by matches/config (corner_model_file.h), null when none.
  std::string corner_model;
  std::shared_ptr<const CornerModel> corner_model_fit;
};

// agents.kick.*: kick speeds.
struct KickParams {
  double shoot_speed = 8.0;            // m/s
  double pass_speed_min = 2.0;         // m/s
  double pass_speed_max = 8.0;         // m/s
  double pass_arrival_speed = 3.0;     // m/s wanted at the receiver
  double lob_speed = 6.0;              // m/s
  double lob_angle = 0.65;             // rad
  double lob_pass_angle = 0.8;         // rad, a lob pass's elevation
  double lob_pass_clearance = 0.05;    // m above the robots' height over every opponent below it
  double lob_pass_catch_margin = 0.5;  // m before the receiver's mouth the bounces are low
  double aim_tolerance = 0.05;         // rad of heading error allowed when kicking
  double push_aim_tolerance = 0.02;  // rad: the same for a push pass (the pusher waits on its line)
  double push_aim_omega = 0.1;  // rad/s: a push pass waits for the rotation to settle below this
  double hold_still_budget =
      0.7;                        // s: held still this long with the ball, the pass goes when aimed
  double hold_still_speed = 0.1;  // m/s: below this (and hold_still_omega) the robot stands still
  double hold_still_omega = 0.2;  // rad/s
  double detect_speed = 1.0;      // m/s: the ball moving this fast away from the kicker: kicked
  double reach = 0.02;            // m from the front face within which a placed ball is kicked
  double approach_dist = 0.4;     // m behind the ball where the final straight approach begins
  double confirm_time = 0.4;      // s: a restart kick not seen leaving by then is tried again
  double track_vel_sigma =
      0.4;  // m/s: a receiver judges the pass's path once its velocity is this certain
};

// agents.defence.*: the defenders' positions.
struct DefenceParams {
  double block_dist = 3.5;  // m from the own goal centre on the ball-goal line (defender main)
  double mark_dist = 1.0;   // m from a marked opponent, goal-side (defender assists)
  double mark_zone =
      8.0;  // m from our goal: at the opponents' set pieces farther ones are left free
  bool set_piece_man_marking =
      false;                  // at the opponents' set pieces: mark receivers, else cover the posts
  double area_margin = 0.3;   // m the own penalty area is grown by for the one-robot rule
  double area_settle = 0.15;  // m inside that grown area before a robot counts as already in it
};

// agents.motion.*: from a target to a drive command.
struct MotionParams {
  MotionPlanner planner = MotionPlanner::VelocityLimiting;
  double position_gain = 3.0;        // 1/s: proportional velocity towards the sub-target
  double heading_gain = 4.0;         // 1/s
  double arrive_tolerance = 0.05;    // m
  double obstacle_clearance = 0.15;  // m kept between housings when passing an obstacle
  double field_margin = 0.5;         // m the robots may use outside the lines (< border)
  double contact_gap = 0.05;         // m: the drive brakes to keep this gap to every robot
  double goal_area_margin = 0.2;     // m the robots' targets keep outside the opponents' goal area
  double detour_widen = 1.05;        // sub-targets this factor outside an inflated obstacle
  double zone_edge = 0.1;            // m: a target this near a zone's edge is on it (no detour)
  double escape_step =
      0.7853981633974483;  // rad (pi / 4): a turn round a zone's edge per sub-target
};

// agents.goalkeeper.*
struct KeeperParams {
  double line_depth = 0.4;      // m in front of the goal line the keeper stands on
  double cover_fraction = 0.8;  // 0..1 of the goal half width the keeper may move to
  double shot_min_speed = 1.0;  // m/s: a ball towards the goal faster than this is a shot
};

// agents.set_play.*: positioning at restarts and the rule distances the agents keep.
struct SetPlayParams {
  double distance_margin = 0.3;  // m added to the rule distances below
  // The rule distances and times (docs/design.md §3b), by default the referee's (matches/config).
  double opponent_distance = 3.0;      // m from the ball at the opponents' set piece
  double teammate_distance = 2.0;      // m: the taker's team-mates
  double dropped_ball_distance = 1.0;  // m: everyone at a dropped ball
  double in_play_distance = 0.5;       // m the restart's ball moves to be in play ...
  double in_play_sigmas = 2.0;         // ... believed beyond this many sigmas of the estimate
  double kick_limit = 7.0;             // s after START: in play for the defenders
  double taker_wait = 0.5;             // s after START before the taker kicks (receivers settle)
  double corner_receiver_dist = 3.0;   // m: receiver / pusher spot's distance from the goal line
  double corner_receiver_x = 1.0;      // m: its lateral offset from the centre, towards the ball
  double corner_spot_search = 2.5;     // m: how far it may move off that spot for a free lane
  double corner_lane_clearance =
      0.3;  // m: the lane margin (beyond a defender's reach) it looks for
  double corner_lane_closed_fraction =
      0.5;                        // a spot's lanes below this x clearance: searched again
  double corner_spot_grid = 0.5;  // m: the step of its search grid (at most 20 steps each way)
  double corner_spot_drift_cost =
      0.2;  // m of lane margin a metre of drift off the nominal spot costs
  double corner_push_drift_cost = 0.5;  // the same for a corner play that may push (push, auto)
  bool corner_push_forecast =
      true;  // shared positioning: the push's spot only while the push would rank there
  CornerDecide corner_decide = CornerDecide::Taker;  // when an own corner's play is decided
  double corner_decide_delay = 0.25;    // s after the CORNER command before a setup decision
  double corner_spot_keep_bonus = 0.1;  // m of lane margin the current spot is ahead (no wandering)
  double defender_reaction = 0.1;       // s an opponent needs before it moves for a pass
  double retouch_lock = 3.0;     // s the taker stays off the ball after its kick (double touch)
  double fallback_scale = 1e-3;  // a restart where neither skill ranks: soft rankings x this decide
  double pass_floor = 1e-6;      // the least ranking of a pass at a restart (always possible)
};

// agents.mufield.*: the attacker-assist mu-field (thesis Fig. 2.12).
struct AssistFieldParams {
  double goal_weight = 1.0;        // weight of "close to the opponent goal"
  double goal_zero_at = 10.0;      // m at which that term is zero
  double opponent_weight = 0.6;    // Gaussian dip at opponents (negative contribution)
  double opponent_sigma = 1.0;     // m
  double sight_weight = 0.5;       // free line to the ball
  double goal_sight_weight = 0.5;  // free line to the goal
  double ball_dist_min = 2.5;      // m: not closer to the ball than this
  double ball_dist_weight = 0.3;
  double shot_lane_weight =
      1.0;                       // out of the line from the ball to the goal (no blocking the shot)
  double shot_lane_width = 0.8;  // m beyond a housing's reach of that line where the term is zero
  int grid_nx = 24;              // cells across
  int grid_ny = 22;              // cells along the length
};

struct AgentParams {
  RateParams rates;
  ModelParams model;
  RobotBelief robot;
  WorldModelParams worldmodel;
  RoleParams roles;
  PushParams push;
  SkillSelectorParams skill_selector;
  KickParams kick;
  MotionParams motion;
  KeeperParams goalkeeper;
  DefenceParams defence;
  SetPlayParams set_play;
  AssistFieldParams mufield;
  HandlingParams handling;
};

}  // namespace mslsim::agents
