// mslsim learn corner-selector RESULT.json.. -o MODEL.json: the learned corner selector fitted on
// corners results (docs/corners.md "A selector that learns").
#include <sstream>

#include "matches/config/config.h"
#include "matches/corners/corner_model_fit.h"
#include "matches/corners/corner_results.h"
#include "tools/commands.h"
#include "tools/output_file.h"

namespace mslsim::tools {

void add_learn_command(CLI::App& app) {
  auto* learn = app.add_subcommand("learn", "fit a learned selector on results");
  learn->require_subcommand(1);
  auto* cmd = learn->add_subcommand(
      "corner-selector",
      "per play (push, handle) an L2 logistic regression of success on the decision-time "
      "features, cross-validated by situation; auto then plays the higher predicted play "
      "(agents.skill_selector.corner_model)");
  auto paths = std::make_shared<std::vector<std::string>>();
  auto model_out = std::make_shared<std::string>();
  auto json_out = std::make_shared<std::string>();
  auto options = std::make_shared<LearnOptions>();
  auto quiet = std::make_shared<bool>(false);
  cmd->add_option("results", *paths,
                  "corners results (mslsim.corners/1, plain or .gz) with forced push and handle")
      ->required()
      ->type_name("RESULT.json...");
  cmd->add_option("-o,--output", *model_out, "write the model (mslsim.corner_model/1) here")
      ->required()
      ->type_name("MODEL.json");
  cmd->add_option("--folds", options->folds,
                  "k of the cross-validation (folds grouped by situation)")
      ->check(CLI::Range(2, 100))
      ->capture_default_str();
  cmd->add_option("--lambdas", options->lambdas, "the grid of L2 strengths the folds choose from")
      ->delimiter(',')
      ->check(CLI::PositiveNumber)
      ->type_name("L1,L2,..")
      ->capture_default_str();
  cmd->add_option("--json", *json_out, "also write the model to F, - for standard output")
      ->type_name("F");
  cmd->add_flag("--quiet", *quiet, "no table");
  cmd->callback([=] {
    std::vector<NamedResult> results;
    for (const std::string& path : *paths) {
      results.push_back({path, read_corners_result(path)});
    }
    const nlohmann::json model = learn_corner_model(corner_training_set(results), *options);
    write_output_file(*model_out, model.dump(2) + "\n", "-o");
    CommonOptions o;
    o.json_out = *json_out;
    if (!*quiet) print_summary(o, corner_model_table(model) + "model: " + *model_out + "\n");
    write_json_result(o, model);
  });
}

}  // namespace mslsim::tools
