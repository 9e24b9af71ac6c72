// The first-time shot (beyond the thesis, whose ball handling receives, turns and shoots, §1.2):
// a receiver whose reception already faces the goal meets the pass with its mouth turned to the
// aim and kicks it on as it arrives, without the turn that gives the defence its time. Chosen by
// its own ranking: the partial ranking (3.2) of the angle between the reversed pass and the aim,
// times the open fraction of the goal from the meeting point.
#pragma once

#include "agents/motion.h"
#include "agents/scene.h"

namespace mslsim::agents {

// |angle| (rad, [0, pi]) between the way back along the pass (-ball_dir) and the way to the aim.
double first_time_angle(const V2& ball_dir, const V2& meet, const V2& aim);

// The ranking: partial(angle; agents.handling.first_time_angle) x open fraction.
double first_time_ranking(double angle, double open_fraction, const PartialRankingParams& r);

struct FirstTimeShot {
  bool take = false;  // its ranking exceeds agents.handling.first_time_min
  double ranking = 0.0;
  double heading = 0.0;  // facing the aim from the meeting point
  V2 aim = V2::Zero();
  MotionGoal
      goal;  // the centre behind the meeting point along that heading, the kick armed once aimed
};
// For the pass along `ball_dir` (unit) met at `meet` by the receiver of scene `s`.
FirstTimeShot first_time_shot(const Scene& s, const V2& meet, const V2& ball_dir);

}  // namespace mslsim::agents
