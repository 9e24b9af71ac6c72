// How a corner episode ends (docs/design.md §5 mslsim.corners/1 "outcomes"): the judge watches what
// each tick of the episode produced, from the referee's START on, and names the first thing that
// ends the home team's attack: a valid goal, the ball out (an invalid or own goal too), a foul, an
// away robot's touch (the keeper's a save, a capture an interception, any other a block), or
// corner.duration seconds without any of these (a timeout).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include "engine/engine.h"
#include "referee/referee.h"

namespace mslsim {

enum class CornerOutcome : std::uint8_t { Goal, Saved, Blocked, Intercepted, Out, Timeout, Failed };
inline constexpr int kCornerOutcomeCount = 7;
std::string_view to_string(CornerOutcome o);

class CornerJudge {
 public:
  // away_keeper: the defending keeper's id (its touch is a save); duration: corner.duration.
  CornerJudge(int away_keeper, double duration) : away_keeper_(away_keeper), duration_(duration) {}

  // Notes the referee's first START (during positioning only START is looked for).
  void watch_start(std::span<const referee::RefereeEvent> referee_events);
  // One tick of play at simulated time `now`: START, then the tick's referee events, then its
  // engine touches, then the clock. Nothing is judged before START or after the outcome.
  void see_tick(double now, std::span<const referee::RefereeEvent> referee_events,
                std::span<const engine::Event> engine_events);

  const std::optional<double>& start() const { return start_; }
  const std::optional<CornerOutcome>& outcome() const { return outcome_; }
  double time_to_goal() const { return time_to_goal_; }  // s from START, goals only

 private:
  int away_keeper_;
  double duration_;
  std::optional<double> start_;
  std::optional<CornerOutcome> outcome_;
  double time_to_goal_ = 0.0;
};

}  // namespace mslsim
