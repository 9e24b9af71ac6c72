#include "agents/first_time_shot.h"

#include <algorithm>
#include <cmath>

namespace mslsim::agents {

double first_time_angle(const V2& ball_dir, const V2& meet, const V2& aim) {
  const V2 back = -ball_dir;
  const V2 to_aim = aim - meet;
  return std::abs(std::atan2(back.x() * to_aim.y() - back.y() * to_aim.x(), back.dot(to_aim)));
}

double first_time_ranking(double angle, double open_fraction, const PartialRankingParams& r) {
  return strategy::partial_ranking(angle, {r.lambda_max, r.zero_at}) * open_fraction;
}

FirstTimeShot first_time_shot(const Scene& s, const V2& meet, const V2& ball_dir) {
  const AgentParams& p = *s.params;
  FirstTimeShot out;
  const GoalView view = goal_view(s, meet);
  out.aim = view.aim;
  out.ranking = first_time_ranking(first_time_angle(ball_dir, meet, view.aim), view.open_fraction,
                                   p.handling.first_time_angle);
  out.take = out.ranking > p.handling.first_time_min;
  out.heading = std::atan2(view.aim.y() - meet.y(), view.aim.x() - meet.x());
  const V2 h(std::cos(out.heading), std::sin(out.heading));
  MotionGoal& g = out.goal;
  g.target = meet - h * (p.robot.front_offset + p.robot.ball_radius);
  g.heading = out.heading;
  g.handler_on = true;  // a ball the kicker misses is held, then turned and shot
  g.avoid_obstacles = false;
  if (std::abs(wrap_angle(out.heading - s.self.theta)) <= p.kick.aim_tolerance) {
    g.kick = true;
    g.kick_speed = std::min(p.kick.shoot_speed, p.robot.max_kick_speed);
  }
  return out;
}

}  // namespace mslsim::agents
