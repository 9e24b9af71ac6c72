#include <iostream>
#include <optional>

#include "matches/config/guarded_json.h"
#include "matches/config/json_schema.h"
#include "matches/match/log_file.h"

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
      const std::optional<std::string> text = read_whole_file(f);  // plain or gzip
      if (!text) throw InputError("merge: '" + f + "' cannot be read");
      const std::string source = "merge: result file '" + f + "'";
      nlohmann::json shard = read_guarded_json(*text, source);
      // Checked against mslsim.corners/1's JSON Schema (docs/schemas/corners.json) before merging.
      if (const auto bad = schema_violation(shard, embedded_schema("corners")))
        throw InputError(source + ": not a valid mslsim.corners/1 result: " + *bad);
      shards.push_back(std::move(shard));
    }
    CommonOptions o;
    o.json_out = *out;
    write_json_result(o, merge_corner_results(shards));
  });
}

}  // namespace mslsim::tools
