#include "agents/set_plays.h"

#include <algorithm>
#include <cmath>

#include "agents/role_behaviours.h"

namespace mslsim::agents {

namespace {
double heading_to(const V2& from, const V2& to) { return std::atan2(to.y() - from.y(), to.x() - from.x()); }
}  // namespace

double keep_distance(const SetPiece& sp, const SetPlayParams& p) {
  if (sp.kind == RefboxCommandKind::DropBall) return kDroppedBallDistance + p.distance_margin;
  return (sp.ours ? kTeammateDistance : kOpponentDistance) + p.distance_margin;
}

V2 keep_clear(const V2& target, const V2& ball, double dist) {
  const V2 d = target - ball;
  const double len = d.norm();
  if (len >= dist) return target;
  const V2 dir = len > 0.0 ? V2(d / len) : V2(0.0, -1.0);
  return ball + dir * dist;
}

V2 corner_spot(const SetPiece& sp, const SetPlayParams& p, const FieldGeometry& f) {
  const double side = sp.ball.x() >= 0.0 ? 1.0 : -1.0;
  return {side * p.corner_receiver_x, f.half_length() - p.corner_receiver_dist};
}

V2 taker_aim(const SetPiece& sp, const Scene& s, const V2& assist) {
  if (sp.kind == RefboxCommandKind::Corner) return corner_spot(sp, s.params->set_play, *s.field);
  if (sp.kind == RefboxCommandKind::Penalty) return s.opp_goal();
  return assist;
}

strategy::RobotPose taker_pose(const V2& ball, const V2& aim, const AgentParams& p) {
  const V2 d = aim - ball;
  const V2 dir = d.norm() > 0.0 ? V2(d.normalized()) : V2(0.0, 1.0);
  strategy::RobotPose pose;
  pose.pos = ball - dir * (p.robot.front_offset + p.robot.ball_radius + p.kick.reach);
  pose.heading = std::atan2(dir.y(), dir.x());
  return pose;
}

strategy::RobotPose set_play_pose(Role role, const SetPiece& sp, const Scene& s, const V2& assist) {
  const AgentParams& p = *s.params;
  const FieldGeometry& f = *s.field;
  const double keep = keep_distance(sp, p.set_play);
  const bool kickoff = sp.kind == RefboxCommandKind::Kickoff;
  strategy::RobotPose pose;
  V2 target = V2::Zero();
  switch (role) {
    case Role::Goalkeeper: {
      Scene g = s;  // the keeper covers the placed ball
      g.ball.valid = true;
      g.ball.pos = sp.ball;
      g.ball.vel = V2::Zero();
      target = goalkeeper_step(g).goal.target;
      break;
    }
    case Role::AttackerMain:
      if (sp.ours && sp.kind != RefboxCommandKind::DropBall) {
        return taker_pose(sp.ball, taker_aim(sp, s, assist), p);
      }
      // Passive: between the ball and the own goal at the rule distance.
      target = sp.ball + (s.own_goal() - sp.ball).normalized() * keep;
      break;
    case Role::AttackerAssist:
      if (sp.ours && sp.kind == RefboxCommandKind::Corner) target = corner_spot(sp, p.set_play, f);
      else if (kickoff) target = V2(sp.ball.x() + p.set_play.distance_margin + kTeammateDistance,
                                    -p.robot.radius - p.set_play.distance_margin);
      else target = assist;
      break;
    case Role::DefenderMain: {
      Scene g = s;
      g.ball.valid = true;
      g.ball.pos = sp.ball;
      target = block_spot(g);
      break;
    }
    case Role::DefenderAssist:
    case Role::DefenderAssist2: {
      Scene g = s;
      g.ball.valid = true;
      g.ball.pos = sp.ball;
      target = mark_spot(g, role == Role::DefenderAssist ? 0 : 1);
      break;
    }
  }
  target = keep_clear(target, sp.ball, keep);
  if (kickoff) target.y() = std::min(target.y(), -p.robot.radius - p.set_play.distance_margin);
  // Keep on the field.
  const double hx = f.half_width() - p.robot.radius, hy = f.half_length() - p.robot.radius;
  target.x() = std::clamp(target.x(), -hx, hx);
  target.y() = std::clamp(target.y(), -hy, hy);
  target = keep_clear(target, sp.ball, keep);  // the clamp must not bring it back inside
  pose.pos = target;
  pose.heading = heading_to(target, sp.ball);
  return pose;
}

}  // namespace mslsim::agents
