// The actions at the ball that every part uses (thesis §2.2.2.2): aim and kick, the way round
// the ball to the point behind it, the placed ball's straight approach, the kicker's "is it
// gone?" test. Pure functions of one robot's scene: each returns the goal it makes.
#pragma once

#include <algorithm>
#include <cmath>

#include "agents/motion.h"
#include "agents/scene.h"

namespace mslsim::agents {

// The heading from `from` towards `to` (team frame).
inline double heading_to(const V2& from, const V2& to) {
  return std::atan2(to.y() - from.y(), to.x() - from.x());
}

// Where the held ball is: at the mouth, ahead of the centre.
inline V2 mouth_at(const RobotBelief& robot, const V2& pos, double theta) {
  return pos + V2(std::cos(theta), std::sin(theta)) * (robot.front_offset + robot.ball_radius);
}

// Kick speed so that a ball rolling with `bdf` still has `arrival` after `dist` (3.5), (3.6),
// clamped to [lo, hi].
inline double kick_speed_for(double dist, double arrival, double bdf, double lo, double hi) {
  return std::clamp(std::sqrt(arrival * arrival - 2.0 * bdf * dist), lo, hi);
}
// A flat pass over `dist` that arrives at agents.kick.pass_arrival_speed.
double pass_kick_speed(const Scene& s, double dist);

// Standing where it is, facing as it does: the goal every action starts from.
inline MotionGoal hold_goal(const Scene& s) {
  MotionGoal goal;
  goal.target = s.self.pos;
  goal.heading = s.self.theta;
  return goal;
}

// Go around the ball, not through it: `goal` with a zone as wide as the final approach, and
// near the ball no faster than the robot may carry it (the drive's acceleration limits make a
// faster robot swing wide into the ball).
MotionGoal avoid_ball(MotionGoal goal, const V2& ball, const V2& self, const AgentParams& p);

// On the line through the ball along `dir`, behind it, within `across` of the line and no
// farther back than the approach point: from here the robot goes straight in.
bool lined_up_behind(const V2& self, const V2& ball, const V2& dir, double across,
                     const AgentParams& p);

// The taker's way to its place at the placed ball (goal.target, behind it): round the ball to
// the approach point first, then straight in. Its place lies inside the zone avoid_ball keeps
// clear, where no way round is planned: coming from the wrong side it walked into the ball.
MotionGoal approach_placed_ball(MotionGoal goal, const V2& ball, const V2& self,
                                const AgentParams& p);

// Aim the ball at `aim` and kick at `speed` (lob angle 0 = flat) when the heading is right.
// With the ball in the handler the robot turns in place; without, it drives to the ball.
MotionGoal aim_and_kick(const Scene& s, const V2& aim, double speed, double lob);
// A shot of aim_and_kick (`goal` as it returned it, its `speed` and `lob`) not yet aimed, with
// the ball held, is armed for the reactive layer when the team decides on events
// (MotionGoal::kick_armed): every tick's stack would fire it at the tick the turning robot's
// heading first comes within the tolerance; a deliberation a vision frame later often finds the
// heading past it.
MotionGoal arm_shot(MotionGoal goal, const Scene& s, double speed, double lob);
// Whether a held goal's armed shot fires now, for a robot in `self` (the reactive layer).
bool armed_shot_fires(const MotionGoal& goal, const SelfState& self, const KickParams& kick);

// A push pass leaves along the heading the robot has when the kicker fires; a turning robot's
// pose is a latency old and extrapolated, so the pass waits for a settled, tight aim
// (`omega`: the robot's own rotation speed, from its worldmodel).
bool push_pass_aimed(const Scene& s, double omega, const V2& poi);

// The kicker's "is it gone?" test: the ball moving away from the robot.
bool ball_left(const Scene& s);

}  // namespace mslsim::agents
