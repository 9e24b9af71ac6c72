// `mslsim analyze RESULT.json --by F[,F2] [--bins N]` (docs/corners.md "Per-situation
// analysis"): a corners result's paired episodes (each episode and noise draw played with push
// and handle) binned by one decision-time feature or two, and per bin the success of push, of
// handle and of auto with their Wilson intervals, the paired difference push - handle with
// Newcombe's interval and the exact McNemar p, and how often auto chose the push there.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace mslsim {

// Quantile bins of a numeric feature: edges at the values of rank floor(i n / N), i = 1..N-1,
// of the sorted values (equal edges merged); a value x is in the bin [lo, hi) whose edges hold
// it, the last bin closed. A text feature (push_failed) has a bin per value.
//
// {"schema": "mslsim.analysis/1", "by": [F..], "bins_asked", "episodes" (paired units),
//  "missing" (units without a value), "edges": {F: [..]}, "bins": [{"key": [{feature, lo, hi} |
//  {feature, value}], "episodes", "push", "handle", "auto": {goals, rate, ci95}, auto's
//  "push_chosen", "difference", "difference_ci95", "mcnemar_p", "significant"}]}.
// InputError for a result that is not mslsim.corners/1, lacks push or handle, or a feature it
// does not have (the message lists those it has), or bins < 1.
nlohmann::json corner_analysis(const nlohmann::json& result, const std::vector<std::string>& by,
                               int bins);

std::string corner_analysis_table(const nlohmann::json& analysis);

// {goals, episodes, rate, ci95}: a success rate with its Wilson 95% interval (0 of 0: rate 0).
nlohmann::json rate_json(std::int64_t goals, std::int64_t n);

}  // namespace mslsim
