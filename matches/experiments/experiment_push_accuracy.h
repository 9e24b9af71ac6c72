// The thesis' push-accuracy experiment (§5.1) in simulation: a shooter in the corner and a
// pusher pre-oriented at a fixed position; the shooter passes to the point at D_s on the line
// from the pusher to the target (the goal centre); the pusher pushes at the goal. The offset is
// where the ball crosses the goal line, from the target. A shot that crosses the pusher-target
// line more than `discard` from D_s is discarded, as the thesis did.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/engine.h"
#include "matches/config/config.h"
#include "matches/config/default_team.h"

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
  int trials = 20;             // per situation
  double shot_distance = 1.2;  // D_s, m (thesis §5.1)
  double discard = 0.5;        // m (thesis §5.1)
  std::string team{kDefaultTeam};
  std::vector<PushAccuracySituation> situations;  // empty: the two built-in situations
  int threads = 1;
};

std::vector<PushAccuracySituation> default_push_accuracy_situations();

// What one trial measures (§5.1), fed the truth tick by tick; apart from the agents so that a
// scripted push with known geometry can check it. Global frame; the target on the goal line
// y = target.y that the pushed ball must cross.
class PushAccuracyProbe {
 public:
  enum class Result : std::uint8_t { Pending, Kept, Discarded };
  PushAccuracyProbe(Vec2 pusher, Vec2 target, double shot_distance, double discard);
  // The pass was kicked: from the next moving ball on, its straight path is judged.
  void shot() { shot_ = true; }
  // One tick: the ball after the step and the step's engine events. Returns the result so far.
  Result observe(const engine::BallState& ball, std::span<const engine::Event> events);
  Result result() const { return result_; }
  // Where the pass's straight path crosses the pusher-target line, m from the pusher along it
  // (NaN until judged).
  double along() const { return along_; }
  // Signed x of the ball centre where it crossed the goal line, less the target's (kept only).
  double offset() const { return offset_; }

 private:
  Vec2 pusher_, target_, u_, last_v_;
  double shot_distance_, discard_;
  bool shot_ = false, judged_ = false;
  Result result_ = Result::Pending;
  double along_, offset_ = 0.0;
};

// mslsim.experiment.push_accuracy/1
nlohmann::json run_push_accuracy(const PushAccuracyRequest& request);

}  // namespace mslsim
