// The ball holder's way to the goal (the triangle from the ball to the two posts) as a region
// its team-mates keep out of: a housing in it blocks the shot as well as an opponent does
// (seen in the open-goal corner: the passer walking to its assist spot across the mouth).
#pragma once

#include "agents/team_frame.h"

namespace mslsim::agents {

struct ShotLane {
  V2 ball = V2::Zero();
  V2 post_left = V2::Zero();  // the posts' inner edges the shot can pass
  V2 post_right = V2::Zero();
  double margin = 0.0;  // m: a robot centre closer than this to the triangle is in the way
};

// Distance from p to the triangle (0 inside it).
double shot_lane_distance(const ShotLane& lane, const V2& p);

// Where a team-mate at `from` bound for `to` should head now so that it stays out of the lane:
// `to` when the straight way never enters it; else the last point of that way before it
// enters (it waits there for the shot). From within the margin: straight away from the
// triangle; from inside it: out over its side edge towards `to`.
V2 clear_of_shot_lane(const ShotLane& lane, const V2& from, const V2& to);

}  // namespace mslsim::agents
