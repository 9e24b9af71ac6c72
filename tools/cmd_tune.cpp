#include "tools/commands.h"
#include "tools/ledger_options.h"

#include <sstream>

#include "matches/batch/ledger.h"
#include "matches/config/default_team.h"
#include "matches/config/param_grid.h"
#include "matches/corners/tune.h"
#include "tools/corner_options.h"

namespace mslsim::tools {
namespace {

// The `corners` command that plays the best point's training batch: this run's --config, --set,
// teams, seed and episodes, then the best point as --set KEY=V (docs/tune.md).
std::string reproduce_command(const CommonOptions& options, const TuneRequest& request,
                              const nlohmann::json& result) {
  std::vector<std::string> args{"mslsim",     "corners",
                                "--seed",     std::to_string(request.base.seed),
                                "--episodes", std::to_string(request.base.episodes),
                                "--strategy", result["strategy"]};
  if (request.base.home != kDefaultTeam) args.insert(args.end(), {"--home", request.base.home});
  if (request.base.away != kDefaultTeam) args.insert(args.end(), {"--away", request.base.away});
  for (const auto& f : options.config_files) args.insert(args.end(), {"--config", f});
  for (const auto& s : options.sets) args.insert(args.end(), {"--set", s});
  for (const auto& [key, value] : result["best"]["params"].items())
    args.insert(args.end(), {"--set", grid_point_label({{key, value}})});
  return shell_command(args);
}

}  // namespace

void add_tune_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "tune",
      "search several configuration keys at once (NLopt DIRECT-L) on paired corner episodes");
  auto options = std::make_shared<CommonOptions>();
  add_common_options(*cmd, *options);
  auto params = std::make_shared<std::vector<std::string>>();
  auto strategy = std::make_shared<std::string>("auto");
  auto episodes = std::make_shared<int>(100);
  auto evaluations = std::make_shared<int>(30);
  auto validate_seed = std::make_shared<std::uint64_t>(0);
  auto home = std::make_shared<std::string>(kDefaultTeam);
  auto away = std::make_shared<std::string>(kDefaultTeam);
  auto quiet = std::make_shared<bool>(false);
  auto ledger = std::make_shared<LedgerCli>();
  cmd->add_option("--param", *params,
                  "KEY=LO:HI (repeatable): a number key searched within [LO, HI]; home.agents.K or "
                  "away.agents.K for one team")
      ->required()
      ->type_name("KEY=LO:HI");
  cmd->add_option("--strategy", *strategy, "the strategy whose goals are maximised")
      ->check(CLI::IsMember({"push", "handle", "auto"}))
      ->capture_default_str();
  cmd->add_option("--episodes", *episodes, "paired corner situations of every evaluation")
      ->check(at_least(1.0))
      ->capture_default_str();
  cmd->add_option("--evaluations", *evaluations,
                  "the optimiser's budget of evaluations (the start not counted)")
      ->check(at_least(1.0))
      ->capture_default_str();
  auto* validate =
      cmd->add_option(
             "--validate-seed", *validate_seed,
             "play the start and the best again on this seed's situations, paired (McNemar)")
          ->check(unsigned_integer());
  cmd->add_option("--home", *home, "the attacking team (preset or team file)")
      ->capture_default_str();
  cmd->add_option("--away", *away, "the defending team (preset or team file)")
      ->capture_default_str();
  cmd->add_flag("--quiet", *quiet, "no progress lines and no summary");
  add_ledger_options(*cmd, *ledger);
  cmd->callback([=] {
    TuneRequest request;
    request.base.config = resolve_config(*options);
    request.base.seed = options->seed;
    request.base.episodes = *episodes;
    request.base.strategies = parse_corner_strategies({*strategy});
    request.base.home = *home;
    request.base.away = *away;
    request.base.threads = thread_count(*options);
    request.base.progress = !*quiet;
    request.evaluations = *evaluations;
    if (validate->count()) request.validate_seed = *validate_seed;
    for (const auto& p : *params) request.params.push_back(parse_tune_param(p, "--param"));
    nlohmann::json result;
    run_with_ledger(*ledger, [&](const LedgerOptions* ledger_options) {
      result = run_tune(request, ledger_options);
    });
    if (!*quiet) {
      std::string text = tune_table(result);
      if (!result["best"].is_null())
        text +=
            "reproduce the best's training batch: " + reproduce_command(*options, request, result) +
            "\n";
      print_summary(*options, text);
    }
    write_json_result(*options, result);
  });
}

}  // namespace mslsim::tools
