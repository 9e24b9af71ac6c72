// Options every running command takes (docs/design.md §5): --config F, repeated --set key=value,
// --seed S, --threads T, --json F ('-' = standard output).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "matches/config/config.h"

namespace mslsim::tools {

struct CommonOptions {
  std::vector<std::string> config_files;
  std::vector<std::string> sets;
  std::uint64_t seed = 1;
  int threads = 0;  // 0 = all cores
  std::string json_out;
};

// `threads`: whether the command takes --threads (match and solve do not: they run on one thread,
// and an option they would ignore is refused as any unknown one, exit 2).
void add_common_options(CLI::App& cmd, CommonOptions& options, bool threads = true);

// Checks of a numeric option that say what is wrong ("must be >= 0, got -5"); CLI11's own
// NonNegativeNumber and Range print their bounds to six decimals, up to DBL_MAX. The option's
// name is put in front by CLI11.
CLI::Validator at_least(double lo);           // value >= lo
CLI::Validator greater_than(double lo);       // value > lo
CLI::Validator within(double lo, double hi);  // lo <= value <= hi
CLI::Validator
unsigned_integer();  // digits only, within 64 bits: "-1" is not wrapped round, 2^64 not clamped
CLI::Validator positive_integer();  // a count >= 1 that fits an int

// Embedded defaults, then each --config file in order, then each --set in order.
Config resolve_config(const CommonOptions& options);

// Threads to use: --threads, or the machine's cores when 0.
int thread_count(const CommonOptions& options);

// The human summary of a command (its table): on standard output, or on standard error when
// the JSON result goes to standard output (--json -), so that stdout stays one JSON document.
void print_summary(const CommonOptions& options, const std::string& text);

// Write a machine-readable result to --json (nothing when absent). A file is written to a
// temporary beside it and renamed, so a failure never leaves a truncated result behind.
void write_json_result(const CommonOptions& options, const nlohmann::json& result);

// Parse "x,y" (or "x,y,vx,vy", ...) for flag `flag`; throws InputError naming the flag.
std::vector<double> parse_numbers(const std::string& text, std::size_t count,
                                  const std::string& flag);
// Parse a comma list of finite numbers of any length >= 1.
std::vector<double> parse_number_list(const std::string& text, const std::string& flag);

}  // namespace mslsim::tools
