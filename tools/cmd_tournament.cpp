#include "tools/commands.h"

#include "matches/batch/ledger.h"
#include "matches/batch/mpi_ranks.h"
#include "matches/tournament/tournament.h"
#include "matches/tournament/tournament_standings.h"
#include "tools/grid_options.h"
#include "tools/ledger_options.h"

namespace mslsim::tools {

void add_tournament_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "tournament", "a round robin of full matches: every ordered pair of teams plays --games N; standings with "
                    "Bradley-Terry ratings, pairings and KPIs");
  auto options = std::make_shared<CommonOptions>();
  add_common_options(*cmd, *options);
  auto teams = std::make_shared<std::vector<std::string>>();
  auto vary = std::make_shared<std::vector<std::string>>();
  auto games = std::make_shared<int>(0);
  auto half = std::make_shared<double>(0.0);
  auto log_dir = std::make_shared<std::string>();
  auto quiet = std::make_shared<bool>(false);
  auto ledger = std::make_shared<LedgerCli>();
  cmd->add_option("--teams", *teams, "the teams, comma-separated: preset names or team files")
      ->required()
      ->delimiter(',')
      ->type_name("A,B,..");
  cmd->add_option("--vary", *vary,
                  "agents.KEY=V1,V2,..: every team becomes one variant per value, NAME[KEY=V], the value its own "
                  "(repeatable: a grid)")
      ->type_name("KEY=V1,V2");
  cmd->add_option("--games", *games, "games of every ordered pair (both orders of a game share its seed)")
      ->required()
      ->check(at_least(1.0));
  cmd->add_option("--half-duration", *half, "simulated seconds per half (default: referee.half_duration)")
      ->check(greater_than(0.0));
  cmd->add_option("--log-dir", *log_dir, "write one mslsim.log/1 log per game into DIR (and index.jsonl)")
      ->type_name("DIR");
  cmd->add_flag("--quiet", *quiet, "no progress lines and no tables");
  add_ledger_options(*cmd, *ledger);
  cmd->callback([=] {
    TournamentRequest request;
    request.config = resolve_config(*options);
    if (*half > 0) request.config.set_value("referee.half_duration", *half, "--half-duration");
    request.seed = options->seed;
    request.teams = *teams;
    for (const auto& v : *vary) request.vary.push_back(parse_grid_param(v, "--vary"));
    request.games = *games;
    request.threads = thread_count(*options);
    if (!log_dir->empty()) request.log_dir = *log_dir;
    request.progress = !*quiet;
    nlohmann::json result;
    const std::string so_far = "the standings so far: " + shell_command({process_arguments().front(), "standings", ledger->path});
    run_with_ledger(*ledger, [&](const LedgerOptions* ledger_options) { result = run_tournament(request, ledger_options); },
                    so_far);
    if (!is_root()) return;  // rank 0 writes the result and the tables (docs/design.md §5c)
    if (!*quiet) print_summary(*options, standings_table(result));
    write_json_result(*options, result);
  });
}

}  // namespace mslsim::tools
