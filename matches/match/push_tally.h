// The pushes of a match, per team (the match result's "pushes", docs/analysis.md's questions):
// how many started (push plans), how many met the ball (touches by the push action) and how many
// scored (valid goals whose last touch was the credited team's push).
#pragma once

#include <array>
#include <optional>
#include <string_view>

#include <nlohmann/json.hpp>

#include "matches/match/match_loop.h"

namespace mslsim {

class PushTally {
 public:
  // What the loop's last tick produced: its push plans, its touches in order, then its goals.
  void see_tick(const MatchLoop& loop);
  // {"home": {"started", "touched", "scored"}, "away": {...}}
  nlohmann::json to_json() const;

 private:
  struct Counts {
    int started = 0, touched = 0, scored = 0;
  };
  std::array<Counts, 2> teams_{};
  struct Touch {
    Team team;
    bool push;
  };
  std::optional<Touch> last_;
};

}  // namespace mslsim
