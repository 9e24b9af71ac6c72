#include "tools/common_options.h"

#include "matches/batch/mpi_ranks.h"
#include "matches/config/config_rules.h"
#include "matches/match/log_file.h"
#include "tools/output_file.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <limits>
#include <iostream>
#include <optional>
#include <string_view>
#include <thread>

namespace mslsim::tools {

namespace {

// The shortest text that reads back as x ("0", "0.3", "5").
std::string shortest(double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

// A number that is the whole of `s` (NaN and infinity included), or nothing.
std::optional<double> whole_number(std::string_view s) {
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

CLI::Validator bounded(std::function<bool(double)> ok, std::string expectation, std::string name) {
  return CLI::Validator(
      [ok = std::move(ok), expectation](std::string& text) -> std::string {
        const std::optional<double> v = whole_number(text);
        if (!v || !std::isfinite(*v)) return "must be a finite number, got '" + text + "'";
        if (!ok(*v)) return "must be " + expectation + ", got " + text;
        return {};
      },
      std::move(name));
}

}  // namespace

CLI::Validator at_least(double lo) {
  return bounded([lo](double v) { return v >= lo; }, ">= " + shortest(lo),
                 lo == 0.0 ? "NONNEGATIVE" : ">=" + shortest(lo));
}

CLI::Validator greater_than(double lo) {
  return bounded([lo](double v) { return v > lo; }, "> " + shortest(lo),
                 lo == 0.0 ? "POSITIVE" : ">" + shortest(lo));
}

CLI::Validator within(double lo, double hi) {
  return bounded([lo, hi](double v) { return v >= lo && v <= hi; },
                 "in [" + shortest(lo) + ", " + shortest(hi) + "]",
                 "[" + shortest(lo) + ", " + shortest(hi) + "]");
}

CLI::Validator unsigned_integer() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const bool digits = !text.empty() && std::all_of(text.begin(), text.end(), [](char c) {
          return c >= '0' && c <= '9';
        });
        if (!digits) return "must be a whole number >= 0, got '" + text + "'";
        std::uint64_t v = 0;  // from_chars refuses what does not fit, where strtoull would clamp
        const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
        if (r.ec == std::errc::result_out_of_range)
          return "must fit 64 bits (at most 18446744073709551615), got '" + text + "'";
        return {};
      },
      "");  // the type name says UINT already
}

CLI::Validator positive_integer() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const bool digits = !text.empty() && std::all_of(text.begin(), text.end(), [](char c) {
          return c >= '0' && c <= '9';
        });
        int v = 0;
        const auto r = digits ? std::from_chars(text.data(), text.data() + text.size(), v)
                              : std::from_chars_result{};
        if (!digits || r.ec != std::errc() || v < 1)
          return "must be a whole number >= 1 (and at most " +
                 std::to_string(std::numeric_limits<int>::max()) + "), got '" + text + "'";
        return {};
      },
      "");
}

void add_common_options(CLI::App& cmd, CommonOptions& o, bool threads) {
  cmd.add_option("--config", o.config_files,
                 "JSON configuration file(s) over the embedded defaults")
      ->type_name("FILE");
  cmd.add_option("--set", o.sets, "override one key: dotted.key=value (repeatable)")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
  cmd.add_option("--seed", o.seed, "master seed of every random stream")
      ->check(unsigned_integer())
      ->capture_default_str();
  if (threads)
    cmd.add_option("--threads", o.threads,
                   "worker threads (0 = all cores); results do not depend on it")
        ->check(at_least(0.0))
        ->capture_default_str();
  cmd.add_option("--json", o.json_out, "write the machine-readable result to FILE ('-' = stdout)")
      ->type_name("FILE");
}

Config resolve_config(const CommonOptions& o) {
  Config config = Config::defaults();
  for (const auto& f : o.config_files) config.merge_file(f);
  for (const auto& s : o.sets) config.set(s);
  // The world's relations between keys; a team's (agents.*) are checked once its file is laid
  // under.
  check_config_rules(config, "--config/--set", /*world_only=*/true);
  return config;
}

int thread_count(const CommonOptions& o) {
  const unsigned n = std::thread::hardware_concurrency();
  const int cores = n == 0 ? 1 : static_cast<int>(n);
  if (o.threads <= 0) return cores;
  if (o.threads > cores && is_root())  // said once, by rank 0: more threads than cores only share
                                       // the cores, results are the same
    std::cerr << "mslsim: note: --threads " << o.threads << " is more than the " << cores
              << " cores here; all " << o.threads
              << " threads run, sharing the cores (results do not depend on it)\n";
  return o.threads;
}

void print_summary(const CommonOptions& o, const std::string& text) {
  (o.json_out == "-" ? std::cerr : std::cout) << text << std::flush;
}

void write_json_result(const CommonOptions& o, const nlohmann::json& result) {
  if (o.json_out.empty()) return;
  write_output_file(o.json_out, result.dump(2) + "\n", "--json",
                    o.json_out != "-" && is_gzip_path(o.json_out));
}

namespace {
double parse_one(std::string_view part, const std::string& flag, const std::string& text) {
  std::string s(part);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.erase(s.begin());
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  const std::optional<double> v = whole_number(s);
  if (!v) throw InputError(flag + " '" + text + "': '" + s + "' is not a number");
  if (!std::isfinite(*v))
    throw InputError(flag + " '" + text + "': NaN and infinity are not allowed");
  return *v;
}
}  // namespace

std::vector<double> parse_number_list(const std::string& text, const std::string& flag) {
  std::vector<double> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    out.push_back(parse_one(std::string_view(text).substr(start, comma - start), flag, text));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

std::vector<double> parse_numbers(const std::string& text, std::size_t count,
                                  const std::string& flag) {
  auto v = parse_number_list(text, flag);
  if (v.size() != count)
    throw InputError(flag + " '" + text + "': expected " + std::to_string(count) +
                     " comma-separated numbers, got " + std::to_string(v.size()));
  return v;
}

}  // namespace mslsim::tools
