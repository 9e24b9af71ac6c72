// The turn to the shot after a reception (beyond the thesis): the way round that swings the ball
// away from the nearest opponent, when its ranking beats the shorter turn's. The away turn ranks
// the partial ranking (3.2) of the opponent's distance from the ball (agents.handling.
// turn_away_dist: the nearer, the more it pays); the shorter turn ranks the fraction of a full
// turn the away turn would add.
#pragma once

#include "agents/scene.h"

namespace mslsim::agents {

// +1 (counter-clockwise) or -1: the rotation that moves the mouth at heading `theta` away from
// `blocker` (`mouth`: where the held ball is).
int away_direction(double theta, const V2& mouth, const V2& blocker);

// The two rankings for a turn of `error` (rad, the short way's signed angle to the aim) with the
// nearest opponent `dist` m from the ball.
double away_turn_ranking(double dist, const PartialRankingParams& r);
double short_turn_ranking(double error);

// The rotation direction of the turn to `want` (+1 / -1), for the ball holder of scene `s`: the
// short way unless the away turn ranks higher (agents.handling.turn_away); 0 when there is no
// opponent or no turn to make.
int turn_direction(const Scene& s, double want);

// The heading to command on the way round in direction `dir`: `want` when it is within `step`
// (agents.handling.turn_away_step) either way or that way, else that step ahead of `theta`.
double turn_heading(double theta, double want, int dir, double step);

}  // namespace mslsim::agents
