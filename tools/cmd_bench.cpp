#include <iostream>

#include "tools/bench.h"
#include "tools/bench_table.h"
#include "tools/commands.h"

namespace mslsim::tools {

void add_bench_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("bench",
                                 "throughput and micro-benchmarks, each as a ratio against a "
                                 "baseline run in the same process");
  auto options = std::make_shared<CommonOptions>();
  add_common_options(*cmd, *options, false);  // measured on one thread: no --threads
  auto only = std::make_shared<std::vector<std::string>>();
  cmd->add_option("--only", *only,
                  "parts to measure (default engine,strategy,agents,matches; memory only when "
                  "named: minutes)")
      ->check(CLI::IsMember({"engine", "strategy", "agents", "matches", "memory"}))
      ->delimiter(',');
  auto memory = std::make_shared<std::vector<int>>(BenchOptions{}.memory_situations);
  cmd->add_option("--memory-situations", *memory,
                  "the memory part's corner batches, in situations (x 3 strategies); the held "
                  "records are measured at the first two")
      ->check(CLI::PositiveNumber)
      ->delimiter(',')
      ->capture_default_str();
  auto games = std::make_shared<std::vector<int>>(BenchOptions{}.memory_games);
  cmd->add_option(
         "--memory-games", *games,
         "the memory part's tournaments of two teams, in games of each ordered pair (x 2); "
         "the held records are measured at the first two")
      ->check(CLI::PositiveNumber)
      ->delimiter(',')
      ->capture_default_str();
  auto half = std::make_shared<double>(BenchOptions{}.memory_half_duration_s);
  cmd->add_option("--memory-half-duration", *half,
                  "the halves of those tournaments' games, simulated seconds")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  auto quick = std::make_shared<bool>(false);
  cmd->add_flag("--quick", *quick, "short measurements (a smoke run, figures are rough)");
  cmd->callback([options, only, quick, memory, games, half] {
    BenchOptions bench{resolve_config(*options),
                       options->seed,
                       *quick ? 0.02 : 0.3,
                       *quick,
                       *memory,
                       *games,
                       *half};
    if (bench.memory_situations.size() < 2)
      throw InputError("--memory-situations: give two sizes or more (the slope is between them)");
    if (bench.memory_games.size() < 2)
      throw InputError("--memory-games: give two sizes or more (the slope is between them)");
    const std::vector<std::string> parts =
        only->empty() ? std::vector<std::string>{"engine", "strategy", "agents", "matches"} : *only;
    nlohmann::json result = {{"schema", "mslsim.bench/1"},
                             {"seed", options->seed},
                             {"config_hash", bench.config.hash()}};
    for (const auto& part : parts) {
      nlohmann::json r;
      if (part == "engine")
        r = bench_engine(bench);
      else if (part == "strategy")
        r = bench_strategy(bench);
      else if (part == "agents")
        r = bench_agents(bench);
      else if (part == "matches")
        r = bench_matches(bench);
      else
        r = bench_memory(bench);
      // Each part's figures as it finishes; the JSON only with --json (docs/design.md §5).
      print_summary(*options, bench_table(part, r));
      result[part] = std::move(r);
    }
    write_json_result(*options, result);
  });
}

}  // namespace mslsim::tools
