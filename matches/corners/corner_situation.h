// A corner episode's situation (docs/design.md §5 "paired"): where the corner is, the home
// team's pusher / receiver spot, and every robot's pose at the CORNER command. It is derived from
// (seed, episode) and the corner.* keys only, never from the strategy, so that episode k is the
// same situation for push, handle and auto.
#pragma once

#include <cstdint>

#include <nlohmann/json.hpp>

#include "messages/messages.h"
#include "matches/config/config.h"

namespace mslsim {

struct CornerSituation {
  int episode = 0;
  double corner_x_sign = 1.0;       // +1: the corner at +x, -1: at -x (home attacks +y)
  double receiver_dist = 0.0;       // m from the goal line: the pusher / receiver spot
  double receiver_x = 0.0;          // m lateral offset towards the ball
  Vec2 ball;                        // where the corner is taken (the referee's corner spot)
  Vec2 spot;                        // the pusher / receiver spot (global frame)
  Pose home_start[kRobotsPerTeam];  // where the robots are at the CORNER command; the
  Pose away_start[kRobotsPerTeam];  // positioning phase moves them to their set-play places
};

CornerSituation corner_situation(const Config& config, std::uint64_t seed, int episode);

// What a result's episode record and a corner log's header say of it (docs/logs.md): the side
// ("right" is +x, on the right of the attacking home team facing the goal it attacks),
// corner_x_sign, the ball's corner spot, the spot's distance from the goal line and lateral offset,
// and the spot; points as [x, y], metres.
nlohmann::json corner_situation_json(const CornerSituation& situation);

}  // namespace mslsim
