// The game phase as the team sees it (docs/design.md §3b): what the RefBox commands do to it, and
// when a restart's ball is in play. STOP, GOAL and the halves' start stop the robots; a set-piece
// command starts the positioning; START begins the restart (a dropped ball is in play at once)
// or resumes play; the ball is in play once it moved the rule's distance from its spot, or,
// for the passive team, after the rule's time.
#pragma once

#include <array>
#include <cstdint>

#include "agents/scene.h"
#include "agents/set_plays.h"
#include "agents/team_frame.h"
#include "agents/world_model.h"

namespace mslsim::agents {

enum class Phase : std::uint8_t {
  Play,         // ball in play (normal game)
  Stopped,      // STOP, GOAL, before a half: stand still
  Positioning,  // a set piece was given: move to the set-play poses
  Restart,      // START given, ball not yet in play
  Halted,       // half time, end of game
};

struct GamePhase {
  Phase phase = Phase::Play;
  SetPiece set_piece;         // the last set piece given (team frame)
  double t_start = 0.0;       // s: its START
  V2 live_ball = V2::Zero();  // the placed ball where the team sees it before it is in play

  bool set_play() const { return phase == Phase::Positioning || phase == Phase::Restart; }
  bool stopped() const { return phase == Phase::Stopped || phase == Phase::Halted; }
  // An own corner (the corner play), in any phase until the next set piece.
  bool our_corner() const { return set_piece.ours && set_piece.kind == RefboxCommandKind::Corner; }
};

// What a RefBox command did to the phase (the team agent resets its parts accordingly).
enum class PhaseChange : std::uint8_t {
  Stopped,        // STOP, GOAL, FIRST_HALF, SECOND_HALF
  Halted,         // HALF_TIME, END_GAME
  Started,        // START after the positioning: the ball is back on its spot
  Resumed,        // START without a set piece before it
  SetPieceGiven,  // a set-piece command: positioning begins
};
struct PhaseStep {
  GamePhase next;
  PhaseChange change = PhaseChange::Stopped;
};
// A RefBox command as a part hears it (agents/part.h): what it did to the game phase, the phase
// after it, and when.
struct PhaseEvent {
  PhaseChange change = PhaseChange::Stopped;
  const GamePhase& next;
  double t = 0.0;
};
PhaseStep apply_refbox(const GamePhase& now, const RefboxCommand& c, Team team,
                       const TeamFrame& frame);

// A restart's ball in play (docs/design.md §3b), judged by the team's most certain own view of the
// ball (`best`, null when none): moved agents.set_play.in_play_distance plus in_play_sigmas of
// its noise (a far robot's estimate of a still ball wanders by more than the rule's half metre),
// or, for the passive team, agents.set_play.kick_limit after START. The passive team keeps its
// distance from the ball where it is (a taker may nudge it up to the in-play distance before it is
// in play), never less than from its spot.
struct RestartWatch {
  bool in_play = false;
  V2 live_ball = V2::Zero();
};
// The team's most certain own view of the ball (its robots in play, own vision), null when none.
const BallBelief* most_certain_own_ball(const std::array<Scene, kRobotsPerTeam>& scenes,
                                        const std::array<bool, kRobotsPerTeam>& active);
RestartWatch watch_restart(const GamePhase& g, const BallBelief* best, double t,
                           const SetPlayParams& p);

}  // namespace mslsim::agents
