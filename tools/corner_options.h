// Command-line values of the corner batches (`corners`, `sweep`): the strategy list and the
// shard, parsed into the corner benchmark's types with errors naming the option.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "agents/params.h"
#include "matches/corners/corner_request.h"

namespace mslsim::tools {

// --draws N (an integer >= 1: the noise draws of every situation, docs/corners.md).
void add_draws_option(CLI::App& cmd, int& draws);

// "K/N" with 1 <= K <= N; InputError naming --shard otherwise.
Shard parse_shard(const std::string& text);
// "push", "handle", "auto" -> strategies, in the order given; InputError naming --strategy for
// anything else or a strategy given twice.
std::vector<agents::CornerStrategy> parse_corner_strategies(const std::vector<std::string>& names);
// --log-gz and --log-only (matches/corners/corner_logs.h) into `request`; InputError naming the
// option when either is given without --log-dir, or for a bad filter.
void set_log_options(CornerRequest& request, bool gzip, const std::string& only);

}  // namespace mslsim::tools
