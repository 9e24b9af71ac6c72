#include "agents/rule_keeping.h"

#include <cmath>

#include "agents/ball_actions.h"

namespace mslsim::agents {

V2 dribble_to(const BallHandlingClock& clock, const V2& target, const V2& self_pos,
              const V2& opp_goal, const AgentParams& p) {
  // The rule's dribble distance is the ball's from where it was caught (docs/design.md §3b).
  const double heading = heading_to(self_pos, opp_goal);
  const V2 to_mouth = mouth_at(p.robot, target, heading) - target;
  const V2 from_catch = target + to_mouth - clock.catch_pos;
  const double limit = p.skill_selector.dribble_limit;
  return from_catch.norm() <= limit
             ? target
             : V2(clock.catch_pos + from_catch.normalized() * limit - to_mouth);
}

RetouchLock lock_taker(int taker, double t, const SetPlayParams& p) {
  return {taker, t + p.retouch_lock};
}

RetouchLock release_lock(RetouchLock lock, double t, bool mate_has_ball, bool intercepted) {
  if (lock.id != 0 && (t >= lock.until || mate_has_ball || intercepted)) lock.id = 0;
  return lock;
}

AreaMoves keep_penalty_area(const std::array<RobotIntent, kRobotsPerTeam>& intents,
                            const TeamView& team, int taker) {
  const AgentParams& p = team.p;
  const GamePhase& g = team.game;
  std::array<AreaRequest, kRobotsPerTeam> req{};
  std::array<int, kRobotsPerTeam> who{};
  int n = 0;
  for (int i = 0; i < kRobotsPerTeam; ++i) {
    if (!team.active[i] || i + 1 == p.roles.goalkeeper_id) continue;
    const RobotIntent& in = intents[i];
    const std::optional<Role> role = team.roles[i];
    const SelfState& self = team.scenes[i].self;
    AreaRequest& r = req[n];
    r.pos = self.pos;
    r.target = in.goal.target;
    // A stand-in goalkeeper is a field robot for the referee, but its post is not negotiable.
    r.movable = (!in.stop || g.phase == Phase::Stopped) && !in.goal.velocity_mode &&
                !self.has_ball && role != Role::Goalkeeper;
    // The robot going for the ball: the taker at a restart, the attacker main in play.
    r.urgent = g.set_play() ? i + 1 == taker : role == Role::AttackerMain;
    r.rank = role == Role::DefenderMain ? 1 : 0;
    who[n++] = i;
  }
  std::optional<strategy::Circle> keep_out;
  if (g.set_play())
    keep_out = strategy::Circle{g.live_ball, keep_distance(g.set_piece, p.set_play)};
  const AreaRuling ruling = keep_penalty_area_rule(std::span<const AreaRequest>(req.data(), n),
                                                   guarded_area(team.field, p.defence.area_margin),
                                                   p.defence.area_settle, keep_out);
  AreaMoves moves{};
  for (int k = 0; k < n; ++k)
    if (ruling.moved[k]) moves[who[k]] = ruling.targets[k];
  return moves;
}

RobotIntent walk_to(RobotIntent in, const V2& target) {
  in.goal.target = target;
  if (in.stop) {
    in.stop = false;
    in.action = ActionKind::MoveTo;
  }
  return in;
}

strategy::Circle set_piece_zone(const V2& ball, double keep, const AgentParams& p) {
  const double zone = keep - 0.5 * p.set_play.distance_margin;
  return {ball, zone - p.robot.radius - p.motion.obstacle_clearance};
}

}  // namespace mslsim::agents
