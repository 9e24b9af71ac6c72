#include "matches/corners/corner_fast_positioning.h"

#include <algorithm>
#include <cmath>

namespace mslsim {

namespace {
// The rounds end after this many successive calm rounds: one calm round may only be the defence
// not having seen the attack's last move yet.
constexpr int kCalmRounds = 2;
}  // namespace

FastPositioning fast_positioning(const Config& c) {
  return {c.integer("corner.fast_positioning_rounds"), c.number("corner.fast_positioning_look"),
          c.number("corner.fast_positioning_settled"), c.number("corner.fast_positioning_gap")};
}

int fast_position(MatchLoop& loop, const FastPositioning& p, CornerJudge& judge) {
  int calm = 0, played = 0;
  for (int round = 0; round < p.rounds && !judge.start(); ++round) {
    ++played;
    const double until = loop.time() + p.look;
    while (loop.time() < until && !judge.start()) {
      loop.tick();
      judge.watch_start(loop.referee_events());
    }
    if (judge.start()) break;
    double moved = 0.0;
    for (Team t : {Team::Home, Team::Away})
      for (int id = 1; id <= kRobotsPerTeam; ++id) {
        const engine::RobotState& r = loop.world().robot(t, id);
        if (!r.active) continue;
        const agents::RobotStatus st = loop.team(t).status(id);
        if (!st.role) continue;
        const Pose target{st.target.x, st.target.y, st.target_heading};
        moved = std::max(moved, std::hypot(target.x - r.x, target.y - r.y));
        // Never onto another robot (overlapping bodies would be thrown apart): it walks.
        if (loop.world().robot_clearance(t, id, target) < p.gap) continue;
        loop.world().place_robot(t, id, target);
      }
    calm = moved < p.settled ? calm + 1 : 0;
    if (calm >= kCalmRounds) break;
  }
  return played;
}

}  // namespace mslsim
