#include <iostream>
#include <optional>

#include "matches/corners/corner_results.h"
#include "tools/commands.h"

#include "matches/corners/corner_benchmark.h"

namespace mslsim::tools {

void add_merge_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "merge", "combine the --shard K/N results of one corners run into the unsharded result");
  auto files = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>("-");
  cmd->add_option("results", *files, "shard results (mslsim.corners/1 JSON)")
      ->required()
      ->type_name("F...");
  cmd->add_option("--json", *out, "where to write the merged result ('-' = stdout)")
      ->capture_default_str();
  cmd->callback([=] {
    std::vector<nlohmann::json> shards;
    for (const auto& f : *files) {
      // Checked against mslsim.corners/1's JSON Schema (docs/schemas/corners.json) before merging.
      shards.push_back(read_corners_result(f));
    }
    CommonOptions o;
    o.json_out = *out;
    write_json_result(o, merge_corner_results(shards));
  });
}

}  // namespace mslsim::tools
