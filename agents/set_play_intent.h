// A robot at its set-play pose (agents/set_plays.h): before START (and for the passive team
// until the ball is in play) with the handler off and the taker going round the ball to its
// place; after START of an own set piece, the taker's team-mates hold their spots. A corner
// pusher pre-orients (agents/corner_receiver.h corner_preorient).
#pragma once

#include "agents/corner_decision.h"
#include "agents/robot_intent.h"
#include "agents/team_view.h"

namespace mslsim::agents {

// `positioning`: before START; `taker`: the restart taker (0 = none); `corner` and `for_push`:
// the corner play's positioning and its receiver's (agents/corner_play.h).
RobotIntent set_play_intent(const TeamView& team, int id, Role role, bool positioning, int taker,
                            CornerPositioning corner, bool for_push);

}  // namespace mslsim::agents
