// The start of a corner episode: the situation's robots on the field, the defence
// reduced to corner.defenders field robots and its keeper (the thesis' own corner experiments,
// §5.1, had a keeper only), the home team's corner strategy pinned, and the referee's CORNER for
// the home team at the corner arc of the situation's side.
#pragma once

#include "agents/params.h"
#include "matches/corners/corner_situation.h"
#include "matches/match/match_loop.h"

namespace mslsim {

// Returns the ball's corner spot.
Vec2 set_up_corner(MatchLoop& loop, const CornerSituation& situation,
                   agents::CornerStrategy strategy, int defenders);

}  // namespace mslsim
