#include "tools/commands.h"
#include "tools/ledger_options.h"

#include "matches/config/default_team.h"
#include "matches/batch/mpi_ranks.h"
#include "matches/corners/sweep.h"
#include "tools/corner_options.h"
#include "tools/grid_options.h"

namespace mslsim::tools {

void add_sweep_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("sweep", "a grid over configuration keys on paired corner episodes; names the best");
  auto options = std::make_shared<CommonOptions>();
  add_common_options(*cmd, *options);
  auto params = std::make_shared<std::vector<std::string>>();
  auto strategies = std::make_shared<std::vector<std::string>>();
  auto episodes = std::make_shared<int>(100);
  auto home = std::make_shared<std::string>(kDefaultTeam);
  auto away = std::make_shared<std::string>(kDefaultTeam);
  auto quiet = std::make_shared<bool>(false);
  auto ledger = std::make_shared<LedgerCli>();
  cmd->add_option("--param", *params, "key=v1,v2,... (repeatable: the grid is every combination); home.agents.K or away.agents.K for one team")
      ->required()
      ->type_name("KEY=V1,V2");
  cmd->add_option("--strategy", *strategies, "strategies (default auto); the first judges the best")
      ->delimiter(',')
      ->check(CLI::IsMember({"push", "handle", "auto"}));
  cmd->add_option("--episodes", *episodes, "paired corner episodes per grid point")
      ->check(at_least(0.0))
      ->capture_default_str();
  cmd->add_option("--home", *home, "the attacking team (preset or team file)")->capture_default_str();
  cmd->add_option("--away", *away, "the defending team (preset or team file)")->capture_default_str();
  cmd->add_flag("--quiet", *quiet, "no progress lines and no table");
  add_ledger_options(*cmd, *ledger);
  cmd->callback([=] {
    CornerRequest request;
    request.config = resolve_config(*options);
    request.seed = options->seed;
    request.episodes = *episodes;
    request.strategies = {agents::CornerStrategy::Auto};
    if (!strategies->empty()) request.strategies = parse_corner_strategies(*strategies);
    request.home = *home;
    request.away = *away;
    request.threads = thread_count(*options);
    request.progress = !*quiet;
    std::vector<GridParam> grid;
    for (const auto& p : *params) grid.push_back(parse_grid_param(p, "--param"));
    nlohmann::json result;
    run_with_ledger(*ledger, [&](const LedgerOptions* ledger_options) { result = run_sweep(request, grid, ledger_options); });
    if (!is_root()) return;  // rank 0 writes the result and the table (docs/design.md §5c)
    if (!*quiet) print_summary(*options, sweep_table(result));
    write_json_result(*options, result);
  });
}

}  // namespace mslsim::tools
