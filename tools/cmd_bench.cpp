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
  cmd->add_option("--only", *only, "parts to measure (default all)")
      ->check(CLI::IsMember({"engine", "strategy", "agents", "matches"}))
      ->delimiter(',');
  auto quick = std::make_shared<bool>(false);
  cmd->add_flag("--quick", *quick, "short measurements (a smoke run, figures are rough)");
  cmd->callback([options, only, quick] {
    BenchOptions bench{resolve_config(*options), options->seed, *quick ? 0.02 : 0.3, *quick};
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
      else
        r = bench_matches(bench);
      // Each part's figures as it finishes; the JSON only with --json (docs/design.md §5).
      print_summary(*options, bench_table(part, r));
      result[part] = std::move(r);
    }
    write_json_result(*options, result);
  });
}

}  // namespace mslsim::tools
