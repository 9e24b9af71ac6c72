#include <sstream>

#include "matches/config/config.h"
#include "matches/corners/corner_analysis.h"
#include "matches/corners/corner_results.h"
#include "tools/commands.h"

namespace mslsim::tools {

void add_analyze_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("analyze",
                                 "a corners result per situation: push and handle success by one "
                                 "decision-time feature or two");
  auto path = std::make_shared<std::string>();
  auto by = std::make_shared<std::vector<std::string>>();
  auto bins = std::make_shared<int>(5);
  auto json_out = std::make_shared<std::string>();
  cmd->add_option("result", *path, "a corners result (mslsim.corners/1, plain or .gz)")
      ->required()
      ->type_name("RESULT.json");
  cmd->add_option("--by", *by,
                  "the feature to bin by, or two (F,F2: a grid); names in docs/corners.md")
      ->required()
      ->delimiter(',')
      ->type_name("F[,F2]");
  cmd->add_option("--bins", *bins, "quantile bins per numeric feature")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--json", *json_out,
                  "write the analysis (mslsim.analysis/1) to F, - for standard output")
      ->type_name("F");
  cmd->callback([=] {
    const nlohmann::json result = read_corners_result(*path);
    const nlohmann::json analysis = corner_analysis(result, *by, *bins);
    CommonOptions o;
    o.json_out = *json_out;
    print_summary(o, corner_analysis_table(analysis));
    write_json_result(o, analysis);
  });
}

}  // namespace mslsim::tools
