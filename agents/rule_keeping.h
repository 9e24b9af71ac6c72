// The rules the team keeps by itself (docs/design.md §3b), each a small function of what it reads:
// the ball-handling clocks (dribbling at most 3 m from the catch point, holding the ball still
// at most 1 s), the taker's retouch lock (no second touch), at most one field robot in the own
// penalty area (agents/penalty_area_rule.h), no target in the opponents' goal area
// (agents/goal_area_rule.h), and the distance zone round a placed ball.
#pragma once

#include <array>
#include <cmath>
#include <optional>

#include "agents/ball_actions.h"
#include "agents/goal_area_rule.h"
#include "agents/penalty_area_rule.h"
#include "agents/robot_intent.h"
#include "agents/role_assignment.h"
#include "agents/scene.h"
#include "agents/team_view.h"

namespace mslsim::agents {

// ---- ball handling (one robot) -----------------------------------------------------------------

// Where the robot caught the ball it holds, and since when it has stood still with it.
struct BallHandlingClock {
  bool had_ball = false;
  V2 catch_pos = V2::Zero();  // the ball (at the mouth) where it was caught
  double still_since = 0.0;   // s: when the robot last moved or had no ball
};
// The clock after one strategy tick: the catch point is taken when the ball is caught; the
// standstill (agents.kick.hold_still_speed / hold_still_omega, `omega` from the worldmodel) is
// judged by the robot's own view.
inline BallHandlingClock track_ball_handling(BallHandlingClock clock, const SelfState& self,
                                             double omega, double t, const AgentParams& p) {
  if (self.has_ball && !clock.had_ball) clock.catch_pos = mouth_at(p.robot, self.pos, self.theta);
  clock.had_ball = self.has_ball;
  const bool moving =
      self.vel.norm() >= p.kick.hold_still_speed || std::abs(omega) >= p.kick.hold_still_omega;
  if (!self.has_ball || moving) clock.still_since = t;
  return clock;
}
// How far the robot has carried the ball it holds (the rule counts the ball).
inline double dribbled(const BallHandlingClock& clock, const SelfState& self,
                       const RobotBelief& robot) {
  return (mouth_at(robot, self.pos, self.theta) - clock.catch_pos).norm();
}
// Held still with the ball for agents.kick.hold_still_budget: waiting longer is a foul, so a
// pass goes as soon as it is aimed (the push's extra waits are waived).
inline bool must_release(const BallHandlingClock& clock, double t, const KickParams& kick) {
  return t - clock.still_since >= kick.hold_still_budget;
}
// A dribble towards `target` (facing the opponent goal from `self_pos`) cut where the ball
// would be agents.skill_selector.dribble_limit from its catch point (the ball sits at the mouth,
// so a turn moves it too).
V2 dribble_to(const BallHandlingClock& clock, const V2& target, const V2& self_pos,
              const V2& opp_goal, const AgentParams& p);

// ---- the taker's retouch lock (one team) -------------------------------------------------------

// The restart taker stays off the ball after its kick (agents.set_play.retouch_lock) until
// another robot has it.
struct RetouchLock {
  int id = 0;  // the locked robot, 0 = none
  double until = 0.0;
};
RetouchLock lock_taker(int taker, double t, const SetPlayParams& p);
// Released once its time is over, a team-mate other than it holds the ball, or an opponent
// intercepted it.
RetouchLock release_lock(RetouchLock lock, double t, bool mate_has_ball, bool intercepted);

// ---- at most one field robot in the own penalty area (the team) --------------------------------

// Where the rule sends the robots that may not be in the area (index id - 1; nothing for a
// robot left alone). Robots that cannot be moved (velocity mode, with the ball) only occupy
// the area; a stand-in goalkeeper's post is not negotiable.
using AreaMoves = std::array<std::optional<V2>, kRobotsPerTeam>;
// The robot going for the ball (the taker at a restart, the attacker main in play) is the
// urgent one; STOP makes the robots inside without the permit walk out (the set piece that
// follows leaves them too little time); at a set piece the placed ball's zone stays free.
AreaMoves keep_penalty_area(const std::array<RobotIntent, kRobotsPerTeam>& intents,
                            const TeamView& team, int taker);
// An intent sent to `target` by the rule: a standing robot that must move walks.
RobotIntent walk_to(RobotIntent in, const V2& target);

// ---- the opponents' goal area and the placed ball's zone (one robot's motion) ------------------

// No target in the opponents' goal area (grown by agents.motion.goal_area_margin), whatever chose
// it: the target `goal` may drive to.
inline V2 goal_area_target(const MotionGoal& goal, const FieldGeometry& field,
                           const MotionParams& motion) {
  return goal.velocity_mode
             ? goal.target
             : outside_opponent_goal_area(field, motion.goal_area_margin, goal.target);
}
// While positioning, the zone round the placed ball that a robot other than the taker treats as
// an obstacle (no touching it, no crossing the distance circle): half the margin inside the
// ring the targets are on (a target exactly on a zone's edge makes the robot dither around it),
// less the robot's radius and clearance. `keep`: keep_distance of the set piece.
strategy::Circle set_piece_zone(const V2& ball, double keep, const AgentParams& p);
// Whether a robot doing `action` positions for a set piece (its set-play pose, pre-orienting,
// the keeper's cover before the ball is in play): then it keeps out of that zone.
inline bool positions_for_set_piece(ActionKind action, Phase phase) {
  return action == ActionKind::SetPlayPosition || action == ActionKind::PreOrient ||
         (action == ActionKind::KeeperCover && phase != Phase::Play);
}

}  // namespace mslsim::agents
