// Fast positioning of a corner episode (corner.fast_positioning): the teams' walk to their
// set-play places is the same in every episode and takes seconds of simulation, so the robots
// are put there instead, in rounds (a place depends on the others' places: a receiver looks for
// a free lane, the defence answers) until no robot has to move. START may come during a round
// (the robots are placed and still): then no robot is moved any more, the corner is on.
#pragma once

#include "matches/config/config.h"
#include "matches/corners/corner_outcome.h"
#include "matches/match/match_loop.h"

namespace mslsim {

struct FastPositioning {
  int rounds = 10;     // corner.fast_positioning_rounds: at most this many rounds
  double look = 0.12;  // corner.fast_positioning_look: s the agents look between rounds
  double settled =
      0.1;  // corner.fast_positioning_settled: m, a round moving no robot farther is calm
  double gap = 0.005;  // corner.fast_positioning_gap: m kept to every other housing, else it walks
};
FastPositioning fast_positioning(const Config& config);

// Plays the rounds on `loop` (after the CORNER command); `judge` watches for START, which ends
// them. Returns the rounds begun.
int fast_position(MatchLoop& loop, const FastPositioning& params, CornerJudge& judge);

}  // namespace mslsim
