#include "agents/game_phase.h"

namespace mslsim::agents {

PhaseStep apply_refbox(const GamePhase& now, const RefboxCommand& c, Team team,
                       const TeamFrame& frame) {
  PhaseStep out{now, PhaseChange::Stopped};
  GamePhase& g = out.next;
  switch (c.kind) {
    case RefboxCommandKind::Stop:
    case RefboxCommandKind::Goal:
    case RefboxCommandKind::FirstHalf:
    case RefboxCommandKind::SecondHalf:
      g.phase = Phase::Stopped;
      out.change = PhaseChange::Stopped;
      break;
    case RefboxCommandKind::HalfTime:
    case RefboxCommandKind::EndGame:
      g.phase = Phase::Halted;
      out.change = PhaseChange::Halted;
      break;
    case RefboxCommandKind::Start:
      if (now.phase == Phase::Positioning) {
        g.phase = now.set_piece.kind == RefboxCommandKind::DropBall ? Phase::Play : Phase::Restart;
        g.t_start = c.t;
        out.change = PhaseChange::Started;
      } else {
        g.phase = Phase::Play;
        out.change = PhaseChange::Resumed;
      }
      break;
    default:  // a set piece
      g.phase = Phase::Positioning;
      g.set_piece.kind = c.kind;
      g.set_piece.ours = c.team && *c.team == team;
      g.set_piece.ball = frame.point(c.ball);
      g.live_ball = g.set_piece.ball;
      out.change = PhaseChange::SetPieceGiven;
      break;
  }
  return out;
}

const BallBelief* most_certain_own_ball(const std::array<Scene, kRobotsPerTeam>& scenes,
                                        const std::array<bool, kRobotsPerTeam>& active) {
  const BallBelief* best = nullptr;
  for (int i = 0; i < kRobotsPerTeam; ++i) {
    const BallBelief& b = scenes[i].ball;
    if (active[i] && b.valid && b.own && (!best || b.sigma < best->sigma)) best = &b;
  }
  return best;
}

RestartWatch watch_restart(const GamePhase& g, const BallBelief* best, double t,
                           const SetPlayParams& p) {
  const SetPiece& sp = g.set_piece;
  RestartWatch w;
  const bool moved =
      best && (best->pos - sp.ball).norm() >= p.in_play_distance + p.in_play_sigmas * best->sigma;
  w.live_ball = sp.ball;
  if (best && !sp.ours && (best->pos - sp.ball).norm() < p.in_play_distance)
    w.live_ball = best->pos;
  w.in_play = moved || (!sp.ours && t - g.t_start >= p.kick_limit);
  return w;
}

}  // namespace mslsim::agents
