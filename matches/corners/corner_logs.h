// The logs of a corner batch's --log-dir (docs/design.md §5c, docs/logs.md): one log per episode
// and strategy, corner_K_STRATEGY.log (or .log.gz with --log-gz), whose header names the episode,
// the strategy and the situation and whose last event is the `outcome`; `--log-only` keeps some of
// them; and index.jsonl, one line per kept log: episode, strategy, outcome, chosen,
// time_to_goal_s, file.
#pragma once

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "agents/params.h"
#include "matches/corners/corner_episode.h"
#include "matches/corners/corner_request.h"
#include "matches/corners/corner_situation.h"

namespace mslsim {

// "corner_3_push.log", "corner_3_push.log.gz"; with a draw >= 0 (--draws N > 1)
// "corner_3_d1_push.log".
std::string corner_log_name(int episode, std::string_view strategy, bool gzip, int draw = -1);

// --log-only "KEY=VALUE,KEY=VALUE,...": keys strategy (push, handle, auto), outcome (goal, saved,
// blocked, intercepted, out, timeout, failed) and chosen (push, pass, ..., none); values of one
// key are alternatives, different keys must all hold. InputError naming the term otherwise.
CornerLogFilter parse_corner_log_filter(std::string_view text);
// "strategy=push,outcome=goal" (the filter as it would be given; "" for none).
std::string to_string(const CornerLogFilter& filter);
bool logs_strategy(const CornerLogFilter& filter,
                   std::string_view strategy);  // worth writing at all
bool keeps_log(const CornerLogFilter& filter, std::string_view strategy, std::string_view outcome,
               std::string_view chosen);

// The header fields of an episode's log: episode, strategy, situation (corner_situation_json).
nlohmann::json corner_log_header(const CornerSituation& situation, agents::CornerStrategy strategy);
// The closing `outcome` event at time t: outcome, time_to_goal_s (null without a goal), chosen,
// episode, strategy (and failure, for a failed episode).
nlohmann::json corner_outcome_event(const CornerEpisode& episode, double t);

// index.jsonl, or index.K-of-N.jsonl for a shard (the shards of one batch may share a folder).
std::string corner_log_index_name(const Shard& shard);
// Writes the index of the logs kept of `episode_results` (a result's records, in their order)
// into the request's --log-dir; the logs themselves are the episodes'.
void write_corner_log_index(const CornerRequest& request, const nlohmann::json& episode_results);

}  // namespace mslsim
