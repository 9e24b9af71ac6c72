// The referee's rule logic as small pure functions of value inputs (one file per concept), so
// that each rule can be checked on hand-built situations. The Referee class sequences them.
// Global frame (docs/design.md §2): home defends the goal at y = -length/2 and attacks +y.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "referee/referee.h"

namespace mslsim::referee {

// ---- field_regions.cpp: where a point lies ----------------------------------------------------

// +1 for the home team (attacks +y), -1 for the away team.
int attack_sign(Team t);
// The team whose own half holds p (y < 0: home; the centre line counts to both, home here).
Team half_owner(Vec2 p);
bool in_own_half(Team t, Vec2 p);  // the centre line belongs to both halves
// Lines belong to the areas they bound (docs/design.md §3b): the boundary counts as inside.
bool in_field(const FieldGeometry& f, Vec2 p);
bool in_penalty_area(const FieldGeometry& f, Team defending, Vec2 p);
bool in_goal_area(const FieldGeometry& f, Team defending, Vec2 p);
Vec2 clamp_to_field(const FieldGeometry& f, Vec2 p);
Vec2 penalty_mark(const FieldGeometry& f, Team defending);
// The restart spot on the penalty-mark line of `defending`'s half on the side of p.
Vec2 nearest_restart_spot(const FieldGeometry& f, double restart_spot_x, Team defending, Vec2 p);
// The ball's place inside the corner arc at `defending`'s goal line on the side of p.
Vec2 corner_spot(const FieldGeometry& f, double inset, Team defending, Vec2 p);

// ---- restart_placement.cpp: where each restart puts the ball -----------------------------------

Restart kickoff_restart(Team team);
// Free kick for the opponents of `offender` where the foul happened (the nearest restart spot
// when that is inside a penalty area); a penalty instead when `penalty_offence` and the foul
// happened in the offender's own penalty area.
Restart foul_restart(const FieldGeometry& f, const RefereeParams& p, Team offender, Vec2 where,
                     bool penalty_offence);
// Dropped ball where the ball is (inside the field; the nearest restart spot in a penalty area).
Restart dropped_ball_restart(const FieldGeometry& f, const RefereeParams& p, Vec2 ball);

// ---- out_of_play.cpp: the whole ball over a line
// -------------------------------------------------

// The opponents of the last toucher restart: a throw-in on the touch line where it crossed; over
// a goal line a corner (last touch by the defending team) or a goal kick (by the attackers).
// No known last touch: a dropped ball inside the field near the crossing.
Restart out_of_play_restart(const FieldGeometry& f, const RefereeParams& p, engine::Line line,
                            Vec2 crossing, std::optional<Team> last_touch_team);

// ---- goal_validity.cpp ------------------------------------------------------------------------

struct GoalContext {
  std::optional<RobotRef> last_touch;
  Vec2 last_touch_robot_position;      // where the last toucher stood when it touched
  std::optional<Team> restart_team;    // the team that took the last restart (empty: nobody)
  std::span<const RobotRef> touchers;  // distinct robots that touched since that START
};

struct GoalDecision {
  Team credited = Team::Home;  // the team attacking the goal the ball entered
  std::optional<RobotRef> scorer;
  bool valid = false;
  GoalInvalidReason reason = GoalInvalidReason::None;
  Restart restart;  // kick-off for the conceding team, or the restart after an invalid goal
};

// `where` is the ball at the goal line (its y sign tells the goal), `z` the ball's bottom height.
GoalDecision judge_goal(const FieldGeometry& f, const RefereeParams& p, double ball_radius,
                        Vec2 where, double z, const GoalContext& ctx);

// ---- set_piece_distances.cpp -------------------------------------------------------------------

// The taker: the active robot of the taking team nearest the ball (lower id on a tie).
std::optional<RobotRef> set_piece_taker(std::span<const engine::RobotState> robots,
                                        std::optional<Team> taking, Vec2 ball);
// Robots that do not keep the set piece's distances (docs/design.md §3b), in state order.
std::vector<RobotRef> too_close_robots(const FieldGeometry& f, const RefereeParams& p,
                                       RefboxCommandKind kind, std::optional<Team> taking,
                                       Vec2 ball, std::span<const engine::RobotState> robots);

// ---- ball_handling_fouls.cpp --------------------------------------------------------------------

// How deep (m) the ball reaches into the convex hull of the robot's housing.
double hull_intrusion(Pose robot, Vec2 ball, double ball_radius);
// Distance dribbled from the catch point, and its part against the robot's heading (m, >= 0).
double dribble_distance(Vec2 catch_point, Vec2 ball);
double backward_dribble(Vec2 catch_point, Vec2 ball, double heading);
bool standing_still(const engine::RobotState& r, double still_speed, double still_omega);

// ---- charging.cpp
// ----------------------------------------------------------------------------------

// A contact between robots of different teams closing faster than the threshold is charging;
// the offender is the robot that drove harder into the other: the larger velocity component
// towards the other robot, taken from `before` (the step before the contact: the collision
// itself has already exchanged momentum in `now`). `where` receives the midpoint.
std::optional<RobotRef> charging_offender(const engine::Event& contact,
                                          std::span<const engine::RobotState> now,
                                          std::span<const engine::RobotState> before,
                                          double closing_speed_threshold, Vec2* where);

const engine::RobotState* find_robot(std::span<const engine::RobotState> robots, Team team, int id);

}  // namespace mslsim::referee
