#include "tools/commands.h"

#include "matches/batch/ledger.h"
#include "matches/batch/mpi_ranks.h"
#include "matches/tournament/tournament.h"
#include "matches/tournament/tournament_standings.h"
#include "tools/command_requests.h"
#include "tools/ledger_options.h"

namespace mslsim::tools {

void add_tournament_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "tournament", "a round robin of full matches: every ordered pair of teams plays --games N; standings with "
                    "Bradley-Terry ratings, pairings and KPIs");
  auto args = std::make_shared<TournamentArgs>();
  TournamentArgs& a = *args;
  add_common_options(*cmd, a.common);
  auto ledger = std::make_shared<LedgerCli>();
  cmd->add_option("--teams", a.teams, "the teams, comma-separated: preset names or team files")
      ->required()
      ->delimiter(',')
      ->type_name("A,B,..");
  cmd->add_option("--vary", a.vary,
                  "agents.KEY=V1,V2,..: every team becomes one variant per value, NAME[KEY=V], the value its own "
                  "(repeatable: a grid)")
      ->type_name("KEY=V1,V2");
  cmd->add_option("--games", a.games, "games of every ordered pair (both orders of a game share its seed)")
      ->required()
      ->check(at_least(1.0));
  cmd->add_option("--half-duration", a.half_duration, "simulated seconds per half (default: referee.half_duration)")
      ->check(greater_than(0.0));
  cmd->add_option("--log-dir", a.log_dir, "write one mslsim.log/1 log per game into DIR (and index.jsonl)")
      ->type_name("DIR");
  cmd->add_flag("--quiet", a.quiet, "no progress lines and no tables");
  add_ledger_options(*cmd, *ledger);
  cmd->callback([=] {
    const TournamentRequest request = tournament_request(*args);
    nlohmann::json result;
    const std::string so_far = "the standings so far: " + shell_command({process_arguments().front(), "standings", ledger->path});
    run_with_ledger(*ledger, [&](const LedgerOptions* ledger_options) { result = run_tournament(request, ledger_options); },
                    so_far);
    if (!is_root()) return;  // rank 0 writes the result and the tables (docs/design.md §5c)
    if (!args->quiet) print_summary(args->common, standings_table(result));
    write_json_result(args->common, result);
  });
}

}  // namespace mslsim::tools
