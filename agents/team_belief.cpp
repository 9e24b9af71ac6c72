#include "agents/team_belief.h"

namespace mslsim::agents {

TeamBelief team_belief(const std::array<WorldModel, kRobotsPerTeam>& wms,
                       const std::array<bool, kRobotsPerTeam>& active,
                       const std::array<RobotStatus, kRobotsPerTeam>& status,
                       const TeamFrame& frame) {
  TeamBelief b;
  const WorldModel* surest = nullptr;
  for (int i = 0; i < kRobotsPerTeam; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const WorldModel& wm = wms[k];
    if (!active[k] || !wm.self_valid()) continue;
    TeamBelief::Robot r;
    r.id = i + 1;
    r.pos = {wm.self_pos().x(), wm.self_pos().y()};
    r.vel = {wm.self_vel().x(), wm.self_vel().y()};
    r.theta = wm.self_theta();
    r.omega = wm.self_omega();
    const V2 target = frame.point(status[k].target);
    r.target = {target.x(), target.y()};
    r.target_heading = frame.heading(status[k].target_heading);
    r.action = status[k].action;
    r.has_ball = wm.has_ball();
    b.robots.push_back(r);
    if (wm.ball().valid && (!surest || wm.ball().sigma < surest->ball().sigma)) surest = &wm;
  }
  if (surest) {
    const BallBelief& ball = surest->ball();
    b.ball = TeamBelief::Ball{
        {ball.pos.x(), ball.pos.y()}, {ball.vel.x(), ball.vel.y()}, ball.z, ball.sigma, ball.age};
    for (const auto& o : surest->opponents())
      if (o.valid) b.opponents.push_back({{o.pos.x(), o.pos.y()}, {o.vel.x(), o.vel.y()}});
  }
  return b;
}

}  // namespace mslsim::agents
