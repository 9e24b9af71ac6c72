// A sweep's best grid point (mslsim.sweep/1 "best", docs/design.md §5): the highest success rate of the
// judged strategy, the points tied with it named as ties, and every point paired against the best
// on the same episodes: the exact McNemar test and Newcombe's interval of the difference
// (matches/statistics.h).
#pragma once

#include <map>
#include <vector>

#include <nlohmann/json.hpp>

namespace mslsim {

// One grid point's episodes: episode -> goal (the judged strategy).
using EpisodeGoals = std::map<int, bool>;

struct SweepBest {
  nlohmann::json best;                       // {"row", "success_rate", "tie", "tied_rows"}
  std::vector<nlohmann::json> against_best;  // per row: {"row", "both", "a_only", "b_only", "neither",
                                             // "mcnemar_p", "difference", "difference_ci95"}, a = the row
};

// The first of the highest rates is "row" (ties keep the earliest grid point: deterministic);
// "tied_rows" lists every row with that rate. An empty sweep has no best (row null).
SweepBest sweep_best(const std::vector<EpisodeGoals>& rows);

}  // namespace mslsim
