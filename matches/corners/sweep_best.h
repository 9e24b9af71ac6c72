// A sweep's best grid point (mslsim.sweep/1 "best", docs/design.md §5): the highest success rate of
// the judged strategy, the points tied with it named as ties, and every point paired against the
// best on the same episodes: the exact McNemar test and Newcombe's interval of the difference
// (matches/statistics.h).
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace mslsim {

// One grid point's episodes: (episode, noise draw) -> goal (the judged strategy).
using EpisodeGoals = std::map<std::pair<int, int>, bool>;

struct SweepBest {
  nlohmann::json best;  // {"row", "success_rate", "tie", "tied_rows"}
  std::vector<nlohmann::json>
      against_best;  // per row: {"row", "both", "a_only", "b_only", "neither",
                     // "mcnemar_p", "difference", "difference_ci95"}, a = the row
};

// The first of the highest rates is "row" (ties keep the earliest grid point: deterministic);
// "tied_rows" lists every row with that rate. An empty sweep has no best (row null).
SweepBest sweep_best(const std::vector<EpisodeGoals>& rows);

// Rows that read the same but played differently (a row's "choices_differ_from"): for each row
// of a sweep's "rows", the other rows whose every strategy scored the same goals of the same
// episodes while some strategy's "chosen" counts (auto's push / pass choices) differ.
std::vector<std::vector<std::size_t>> same_rates_other_choices(const nlohmann::json& rows);

// Auto's choices of a row's strategy as a table shows them: "push 80 / pass 120" ("" if none).
std::string choices_text(const nlohmann::json& strategy);

}  // namespace mslsim
