// The oracle without chance (docs/corners.md "The cross-fitted oracle"): the best of push and
// handle per situation, chosen on one half of its noise draws and scored on the other, so that
// another draw of the same play's noise cannot pass for a better choice. The draws are split
// into even and odd; per situation, the play with more goals in one half is chosen (a tie goes
// to the play with more goals in that half over the whole batch, the push when those are equal
// too) and its goals in the other half are counted; both directions are added.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "matches/statistics.h"

namespace mslsim {

// One episode and noise draw under the three strategies.
struct DrawOutcome {
  int episode = 0;
  int draw = 0;
  bool push = false, handle = false, automatic = false;  // a goal
  std::string auto_chosen;  // "push" or "pass" (handle), what auto played
};

struct CrossFitOracle {
  std::int64_t episodes = 0;  // (episode, draw) units scored: those of situations with both halves
  std::int64_t goals = 0;     // the chosen play's goals on the other half
  std::int64_t auto_goals = 0;   // auto's on the same units
  std::int64_t auto_agrees = 0;  // units where auto played the play the other half favours
  PairedTable against_auto;      // a: the oracle's goal, b: auto's
};

// Nothing scored (episodes 0) without a situation that has draws in both halves.
CrossFitOracle cross_fitted_oracle(const std::vector<DrawOutcome>& draws);

}  // namespace mslsim
