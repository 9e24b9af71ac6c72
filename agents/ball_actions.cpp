#include "agents/ball_actions.h"

#include <algorithm>
#include <cmath>

namespace mslsim::agents {

double pass_kick_speed(const Scene& s, double dist) {
  const KickParams& k = s.params->kick;
  return kick_speed_for(dist, k.pass_arrival_speed, s.bdf, k.pass_speed_min, k.pass_speed_max);
}

MotionGoal avoid_ball(MotionGoal goal, const V2& ball, const V2& self, const AgentParams& p) {
  const double approach = p.robot.front_offset + p.robot.ball_radius + p.kick.approach_dist;
  goal.avoid_extra = true;
  goal.extra = {
      ball, std::max(p.robot.ball_radius, approach - p.robot.radius - p.motion.arrive_tolerance)};
  if ((self - ball).norm() < 2.0 * approach + p.robot.radius)
    goal.speed_limit = p.robot.with_ball_forward;
  return goal;
}

bool lined_up_behind(const V2& self, const V2& ball, const V2& dir, double across,
                     const AgentParams& p) {
  const V2 rel = self - ball;
  const double behind = -rel.dot(dir);
  const double off = std::abs(rel.x() * dir.y() - rel.y() * dir.x());
  const double mouth = p.robot.front_offset + p.robot.ball_radius;
  return behind > 0.0 && off < across &&
         behind <= mouth + p.kick.approach_dist + p.motion.arrive_tolerance;
}

MotionGoal approach_placed_ball(MotionGoal goal, const V2& ball, const V2& self,
                                const AgentParams& p) {
  const V2 back = goal.target - ball;
  if (back.norm() <= 0.0) return goal;
  const V2 dir = -back / back.norm();  // the way the ball will be played
  const double mouth = p.robot.front_offset + p.robot.ball_radius;
  if (lined_up_behind(self, ball, dir, p.robot.ball_radius + p.motion.arrive_tolerance, p)) {
    goal.speed_limit = p.robot.with_ball_forward;
    return goal;
  }
  goal.target = ball - dir * (mouth + p.kick.approach_dist);
  return avoid_ball(goal, ball, self, p);
}

MotionGoal aim_and_kick(const Scene& s, const V2& aim, double speed, double lob) {
  const AgentParams& p = *s.params;
  MotionGoal goal = hold_goal(s);
  const V2 ball = s.ball.valid ? s.ball.pos : s.self.pos;
  const double want = heading_to(s.self.has_ball ? s.self.pos : ball, aim);
  goal.heading = want;
  goal.handler_on = true;
  bool lined_up = s.self.has_ball;
  if (!s.self.has_ball) {
    // Behind the placed or free ball, mouth on it: first to a point behind it (around the
    // ball, not through it), then straight in along the aim.
    const V2 dir(std::cos(want), std::sin(want));
    const double mouth = p.robot.front_offset + p.robot.ball_radius;
    lined_up = lined_up_behind(s.self.pos, ball, dir, p.robot.ball_radius, p);
    if (lined_up) {
      // Into the ball by the reach: stopping within the arrival tolerance must still leave
      // the ball inside the kicker's (and handler's) zone. The final approach, carefully.
      goal.target = ball - dir * (mouth - p.kick.reach);
      goal.avoid_obstacles = false;
      goal.speed_limit = p.robot.with_ball_forward;
    } else {
      goal.target = ball - dir * (mouth + p.kick.approach_dist);
      goal = avoid_ball(goal, ball, s.self.pos, p);
    }
  }
  const double err = std::abs(wrap_angle(want - s.self.theta));
  const V2 mouth =
      s.self.pos + V2(std::cos(s.self.theta), std::sin(s.self.theta)) * p.robot.front_offset;
  const bool at_ball = s.self.has_ball || (s.ball.valid && (s.ball.pos - mouth).norm() <=
                                                               p.robot.ball_radius + p.kick.reach);
  if (err <= p.kick.aim_tolerance && at_ball && lined_up) {
    goal.kick = true;
    goal.kick_speed = std::min(speed, p.robot.max_kick_speed);
    goal.kick_lob_angle = lob;
  }
  return goal;
}

MotionGoal arm_shot(MotionGoal goal, const Scene& s, double speed, double lob) {
  const AgentParams& p = *s.params;
  if (goal.kick || !s.self.has_ball || p.rates.deliberation != Deliberation::OnEvents) return goal;
  goal.kick_armed = true;
  goal.kick_heading = goal.heading;
  goal.kick_speed = std::min(speed, p.robot.max_kick_speed);
  goal.kick_lob_angle = lob;
  return goal;
}

bool armed_shot_fires(const MotionGoal& goal, const SelfState& self, const KickParams& kick) {
  // The condition of aim_and_kick with the ball held (at the ball and lined up by holding it).
  return goal.kick_armed && !goal.kick && self.has_ball &&
         std::abs(wrap_angle(goal.kick_heading - self.theta)) <= kick.aim_tolerance;
}

bool push_pass_aimed(const Scene& s, double omega, const V2& poi) {
  const KickParams& k = s.params->kick;
  const V2 from = s.self.has_ball || !s.ball.valid ? s.self.pos : s.ball.pos;
  const double err = std::abs(wrap_angle(heading_to(from, poi) - s.self.theta));
  return err <= k.push_aim_tolerance && std::abs(omega) <= k.push_aim_omega;
}

bool ball_left(const Scene& s) {
  if (!s.ball.valid || s.self.has_ball) return false;
  const V2 rel = s.ball.pos - s.self.pos;
  return s.ball.vel.norm() >= s.params->kick.detect_speed && s.ball.vel.dot(rel) > 0.0;
}

}  // namespace mslsim::agents
