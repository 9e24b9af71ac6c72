#include "agents/team_roles.h"

#include "agents/set_plays.h"

namespace mslsim::agents {

TeamRoleInputs team_role_inputs(const TeamView& team, const RoleContext& c,
                                const RoleAssignment& roles) {
  const AgentParams& p = team.p;
  const GamePhase& g = team.game;
  const Scene& view = c.view;
  const FieldGeometry& field = team.field;
  const double t = c.t;
  TeamRoleInputs out{{}, c.defensive};
  RoleInputs& in = out.in;
  in.t = t;
  for (int i = 0; i < kRobotsPerTeam; ++i) {
    in.active[i] = team.active[i];
    // Own pose from the robot itself; the coordinator would know it through sharing.
    in.pos[i] = team.active[i] ? team.scenes[i].self.pos : V2::Zero();
  }
  in.ball_holder = view.mates[view.self_id - 1].has_ball
                       ? std::optional<int>(view.self_id)
                       : team.wm[view.self_id - 1].teammate_with_ball();
  if (in.ball_holder && *in.ball_holder == c.locked) in.ball_holder.reset();
  // A robot that has just kicked still feels the ball in its mouth for a few frames: it is not
  // the holder (else the roles swing between it and the pass's receiver every tick).
  if (in.ball_holder && t - c.kicked_at[*in.ball_holder - 1] < p.kick.confirm_time)
    in.ball_holder.reset();
  if (g.set_play() && g.set_piece.ours && c.taker != 0) in.forced_attacker = c.taker;
  // The plan's passer stays attacker main until it has passed; the receiver is the next one.
  if (g.phase == Phase::Play && c.plan.kind != TeamPlan::Kind::None) {
    if (!c.plan.shot)
      in.forced_attacker = c.plan.passer;
    else if (c.plan.receiver != 0)
      in.forced_attacker = c.plan.receiver;
  }
  in.freeze = g.set_play();
  const bool passive = g.set_play() && !g.set_piece.ours;
  const bool defend_now = passive || (view.ball.valid && view.ball.pos.y() < 0.0 &&
                                      team.wm[view.self_id - 1].opponent_controls_ball());
  if (defend_now != out.defensive.on && (passive || t - out.defensive.since >= p.roles.min_dwell))
    out.defensive = {defend_now, t};
  in.defensive = out.defensive.on;
  // Only what the assignment will read (the time to the ball and the mu-field cost).
  const RoleAssignment::Needs needs = roles.needs(in);
  const auto needed = [&](Role r) { return needs.spot[static_cast<int>(r)]; };
  const V2 ball = view.ball.valid ? view.ball.pos : V2::Zero();
  if (needed(Role::DefenderMain) || needed(Role::DefenderAssist) || needed(Role::DefenderAssist2)) {
    thread_local Scene scratch;  // a copy into kept storage: no allocation per tick
    Scene& s = scratch;
    s = view;
    s.ball.valid = true;
    s.ball.pos = ball;
    if (needed(Role::DefenderMain)) in.spot[static_cast<int>(Role::DefenderMain)] = block_spot(s);
    if (needed(Role::DefenderAssist))
      in.spot[static_cast<int>(Role::DefenderAssist)] = mark_spot(s, 0);
    if (needed(Role::DefenderAssist2))
      in.spot[static_cast<int>(Role::DefenderAssist2)] = mark_spot(s, 1);
  }
  if (needed(Role::AttackerAssist))
    in.spot[static_cast<int>(Role::AttackerAssist)] =
        (g.phase != Phase::Play && g.our_corner())
            ? (c.receiver.spot_set ? c.receiver.spot : corner_spot(g.set_piece, p.set_play, field))
            : team.assist.get();
  in.spot[static_cast<int>(Role::AttackerMain)] = ball;
  in.spot[static_cast<int>(Role::Goalkeeper)] = view.own_goal();
  if (needs.time_to_ball) {
    for (int i = 0; i < kRobotsPerTeam; ++i) {
      if (!team.active[i]) continue;  // never read
      const double horizon = 2.0 * field.length / p.robot.max_speed;
      in.time_to_ball[i] =
          view.ball.valid
              ? time_to_ball(in.pos[i], p.robot.max_speed, view.ball.pos, view.ball.vel, view.bdf,
                             horizon, p.robot.front_offset + p.robot.ball_radius)
              : (in.pos[i] - V2::Zero()).norm() / p.robot.max_speed;
      if (i + 1 == c.locked) in.time_to_ball[i] = horizon;
    }
  }
  return out;
}

}  // namespace mslsim::agents
