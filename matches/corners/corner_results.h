// The corner benchmark's results (docs/design.md §5 mslsim.corners/1): one record per played
// episode, the per-strategy statistics and the paired comparisons of a list of records, and the
// merge of shard results into exactly the unsharded result.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "matches/corners/corner_episode.h"

namespace mslsim {

// {"episode", "draw", "strategy", "outcome", "time_to_goal_s" (null without a goal), "chosen",
// "situation" (corner_situation_json), "simulated_s"}, the corner play's "decision" when one was
// made ({t, at: setup|taker, chosen, free_choice, push_rank, pass_rank, push_soft, pass_soft,
// push_failed, features (corner_features_json), and at setup spot_push, spot_pass}), with --trace
// its "trace", and for a failed episode its "failure" and the seed.
nlohmann::json corner_episode_record(const CornerEpisode& episode, std::uint64_t seed);
// The "decision" block of a record: what a chooser of one's own is given (CornerRequest::selector).
nlohmann::json corner_decision_json(const agents::CornerDecisionRecord& decision);

// The decision-time features as {name: value} (agents/corner_features.h; null where not measured).
nlohmann::json corner_features_json(const agents::CornerFeatures& features);

// Statistics of a list of episode records (the "strategies", "paired", "selection" and
// "situations" blocks), each episode and noise draw paired across the strategies:
// Wilson intervals of the success rates, exact McNemar tests of each pair of strategies, the
// selector against the per-episode best forced play (matches/corners/corner_selection.h).
nlohmann::json corner_statistics(const nlohmann::json& episodes,
                                 const std::vector<std::string>& strategies);

// Shard results of the same work -> exactly the unsharded result (outside "timing").
nlohmann::json merge_corner_results(const std::vector<nlohmann::json>& shards);

// A corners result file (plain or gzip) as merge, analyze and learn read it: guarded JSON
// (guarded_json.h), an mslsim.corners/1 object that meets docs/schemas/corners.json. InputError
// naming the file and what is wrong otherwise.
nlohmann::json read_corners_result(const std::string& path);

}  // namespace mslsim
