// The thesis' push-accuracy experiment (§5.1) in simulation: a shooter in the corner and a
// pusher pre-oriented at a fixed position; the shooter passes to the point at D_s on the line
// from the pusher to the target (the goal centre); the pusher pushes at the goal. The offset is
// where the ball crosses the goal line, from the target. A shot that crosses the pusher-target
// line more than `discard` from D_s is discarded, as the thesis did.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "matches/config.h"

namespace mslsim {

struct PushAccuracySituation {
  std::string name;
  double corner_x_sign = 1.0;  // the shooter's corner: +x or -x (home attacks +y)
  double pusher_dist = 0.0;    // m from the goal line
  double pusher_x = 0.0;       // m lateral offset of the pusher towards the ball
};

struct PushAccuracyRequest {
  Config config;
  std::uint64_t seed = 1;
  int trials = 20;           // per situation
  double shot_distance = 1.2;  // D_s, m (thesis §5.1)
  double discard = 0.5;        // m (thesis §5.1)
  std::string team = "thesis2013";
  std::vector<PushAccuracySituation> situations;  // empty: the two built-in situations
  int threads = 1;
};

std::vector<PushAccuracySituation> default_push_accuracy_situations();

// mslsim.experiment.push_accuracy/1
nlohmann::json run_push_accuracy(const PushAccuracyRequest& request);

}  // namespace mslsim
