#include "tools/commands.h"
#include "tools/ledger_options.h"

#include "matches/config/default_team.h"
#include "matches/batch/mpi_ranks.h"
#include "matches/corners/sweep.h"
#include "tools/command_requests.h"
#include "tools/corner_options.h"

namespace mslsim::tools {

void add_sweep_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "sweep", "a grid over configuration keys on paired corner episodes; names the best");
  auto args = std::make_shared<SweepArgs>();
  SweepArgs& a = *args;
  add_common_options(*cmd, a.common);
  auto ledger = std::make_shared<LedgerCli>();
  cmd->add_option("--param", a.params,
                  "key=v1,v2,... (repeatable: the grid is every combination); home.agents.K or "
                  "away.agents.K for one team")
      ->required()
      ->type_name("KEY=V1,V2");
  cmd->add_option("--strategy", a.strategies,
                  "strategies (default auto); the first judges the best")
      ->delimiter(',')
      ->check(CLI::IsMember({"push", "handle", "auto"}));
  cmd->add_option("--episodes", a.episodes, "paired corner episodes per grid point")
      ->check(at_least(1.0))
      ->capture_default_str();
  add_draws_option(*cmd, a.draws);
  cmd->add_option("--home", a.home, "the attacking team (preset or team file)")
      ->capture_default_str();
  cmd->add_option("--away", a.away, "the defending team (preset or team file)")
      ->capture_default_str();
  cmd->add_flag("--quiet", a.quiet, "no progress lines and no table");
  add_ledger_options(*cmd, *ledger);
  cmd->callback([=] {
    const auto request = sweep_request(*args);
    nlohmann::json result;
    run_with_ledger(*ledger, [&](const LedgerOptions* ledger_options) {
      result = run_sweep(request.first, request.second, ledger_options);
    });
    if (!is_root()) return;  // rank 0 writes the result and the table (docs/design.md §5c)
    if (!args->quiet) print_summary(args->common, sweep_table(result));
    write_json_result(args->common, result);
  });
}

}  // namespace mslsim::tools
