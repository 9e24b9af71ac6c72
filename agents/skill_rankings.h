// Rankings in [0, 1] of the attacker main's candidate skills (thesis §2.2.2.1). The push
// ranking is the thesis' (§3.3.1.2, strategy::push_ranking); the thesis gives no formula for the
// others, so each is a sum of partial rankings (3.2) over a measure that a strategy developer
// would name first, with its parameters under agents.skill_selector.*.
#pragma once

#include <optional>

#include "agents/scene.h"

namespace mslsim::agents {

// A rising partial ranking: 0 at x = 0, lambda_max from x >= full (the mirror of (3.2)).
double rising_ranking(double x, double lambda_max, double full);

// Shooting from `from`: 0 in the own half (no goal from there, docs/design.md §3b), else distance
// to the goal (3.2) plus the open fraction of the goal mouth.
double shoot_ranking(const Scene& s, const V2& from);

// A flat pass from `from` to team-mate `mate`: 0 when too short or its lane is blocked; else
// its length (3.2) plus the receiver's own shoot ranking.
// 0..1: how much time a receiver at `receiver` has to turn to the goal with the ball before the
// nearest opponent (the keeper aside) is on it, over agents.skill_selector.pass_pressure_time.
double receiver_freedom(const Scene& s, const V2& from, const V2& receiver);
double pass_ranking(const Scene& s, const V2& from, const RobotTrack& mate);
// The field player (not `self_id`, not the goalkeeper) a flat pass from the ball (or, without
// one, from the robot) ranks best for; 0 when none ranks.
int best_pass_target(const Scene& s, int self_id);
// The same rankings without their yes/no parts (free lanes, receiver freedom; the push's hard
// conditions): what a restart that must be taken compares when neither really ranks.
double soft_pass_ranking(const Scene& s, const V2& from, const RobotTrack& mate);
double soft_push_ranking(const strategy::PushRanking& r);

// Dribbling towards the goal: free space ahead, 0 once the dribble limit is used up.
double dribble_ranking(const Scene& s, double dribbled);

// A lob pass to team-mate `mate` (not in the thesis): the kick at agents.kick.lob_pass_angle
// whose bounces are lower than the ball radius agents.kick.lob_pass_catch_margin before the
// receiver's mouth (its handler takes only such a ball) and that flies agents.robot.height +
// lob_pass_clearance over every opponent under its flight; no opponent may stand where it
// bounces or rolls. Ranked lob_pass_factor x the flat pass's soft ranking x receiver freedom x
// how slowly it arrives (the receive_speed partial over its maximum).
struct LobPass {
  bool found = false;
  double speed = 0.0;           // m/s along the kick
  double angle = 0.0;           // rad above the floor
  double catchable_from = 0.0;  // m from `from` along the pass: the bounces are low from here
  double ranking = 0.0;
};
LobPass lob_pass(const Scene& s, const V2& from, const RobotTrack& mate);

// A lob at the goal: useful when the flat shot is blocked, at about the ideal distance.
double lob_ranking(const Scene& s, const V2& from);

// Receiving the moving ball with the handler at `receiver`: how close the ball's path passes
// and how fast it arrives relative to the receiver.
double receive_ranking(const Scene& s, const V2& receiver);

// The push situation for pusher `pusher` (team frame) and target, filled with the scene's
// obstacles (all robots but the shooter and the pusher).
strategy::PushSituation push_situation(const Scene& s, const V2& shooter, int shooter_id,
                                       const strategy::RobotPose& pusher, const V2& pusher_vel,
                                       int pusher_id, const V2& target, bool ball_shot);
strategy::PushRankingParams push_ranking_params(const AgentParams& p, const FieldGeometry& f);

// Where a push from `pusher` should send the ball: the open part of the goal seen from there,
// kept agents.push.target_inset inside the posts.
V2 push_target(const Scene& s, const V2& pusher, int pusher_id = 0);

// The POI for a planned push (§3.3.1.1): the push mu-field on the reachable part of the line
// from the pusher towards the target, its largest local maximum.
struct PushPlan {
  bool found = false;
  V2 poi = V2::Zero();
  V2 target = V2::Zero();
  strategy::PushRanking ranking;
};
PushPlan plan_push(const Scene& s, const V2& shooter, int shooter_id, const RobotTrack& pusher,
                   bool ball_shot);

}  // namespace mslsim::agents
