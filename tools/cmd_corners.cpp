#include "tools/commands.h"
#include "tools/ledger_options.h"

#include "matches/corners/corner_benchmark.h"
#include "matches/corners/corner_episode_csv.h"
#include "matches/config/default_team.h"
#include "matches/batch/mpi_ranks.h"
#include "matches/match/match_log.h"
#include "tools/command_requests.h"
#include "tools/corner_options.h"

namespace mslsim::tools {

void add_corners_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("corners",
                                 "the corner benchmark: paired active-corner episodes, push versus "
                                 "ball handling (receive, turn, shoot)");
  auto args = std::make_shared<CornersArgs>();
  CornersArgs& a = *args;
  add_common_options(*cmd, a.common);
  auto ledger = std::make_shared<LedgerCli>();
  cmd->add_option("--strategy", a.strategies,
                  "strategies, comma-separated: push, handle, auto (default all)")
      ->delimiter(',')
      ->check(CLI::IsMember({"push", "handle", "auto"}));
  cmd->add_option("--episodes", a.episodes, "situations; each is played once per strategy (paired)")
      ->check(at_least(1.0))
      ->capture_default_str();
  add_draws_option(*cmd, a.draws);
  cmd->add_option(
         "--table", a.table,
         "write one CSV row per episode (episode, draw, strategy, outcome, goal, chosen, the "
         "decision-time features); gzip when F ends in .gz")
      ->type_name("F.csv[.gz]");
  cmd->add_option("--shard", a.shard, "run the K-th of N interleaved slices of the episodes")
      ->capture_default_str();
  cmd->add_option(
         "--log-dir", a.log_dir,
         "write one " + std::string(kLogSchema) + " log per episode into DIR, and DIR/index.jsonl")
      ->type_name("DIR");
  cmd->add_flag("--log-gz", a.log_gz,
                "--log-dir's logs gzip-compressed (corner_K_STRATEGY.log.gz)");
  cmd->add_option("--log-only", a.log_only,
                  "keep only these logs: KEY=VALUE,... with keys strategy, outcome, chosen (e.g. "
                  "outcome=goal,strategy=push)")
      ->type_name("FILTER");
  cmd->add_option("--home", a.home, "the attacking team (preset or team file)")
      ->capture_default_str();
  cmd->add_option("--away", a.away, "the defending team (preset or team file)")
      ->capture_default_str();
  cmd->add_option(
         "--decide", a.decide,
         "when the corner play is decided: taker (at the taker after START, one positioning for "
         "both plays) or setup (before START, each play positioned its own way); "
         "--set agents.set_play.corner_decide=X, default taker")
      ->check(CLI::IsMember({"setup", "taker"}));
  cmd->add_flag(
      "--trace", a.trace,
      "each episode record carries what happened after START: the kick, whether the receiver "
      "reached the pass first, how the ball left its push, the last touch");
  cmd->add_flag("--quiet", a.quiet, "no progress line and no table");
  cmd->add_flag("--no-episodes", a.no_episodes,
                "leave episode_results and situations out of the result: the episodes go to "
                "--ledger or --table as they finish and memory stays flat in --episodes");
  add_ledger_options(*cmd, *ledger);
  cmd->callback([=] {
    const CornerRequest request = corners_request(*args);
    if (args->no_episodes && args->table.empty() && ledger->path.empty())
      throw InputError("--no-episodes needs --ledger or --table: the episodes would be lost");
    // Before the batch: exit 2 now, not after it (rank 0 writes the table).
    if (!args->table.empty() && is_root()) check_corner_csv_path(args->table, "--table");
    std::optional<CornerCsvStream> stream;  // --no-episodes: the table written as they finish
    if (args->no_episodes && !args->table.empty() && is_root())
      stream.emplace(args->table, "--table");
    nlohmann::json result;
    std::optional<std::string> log_failure;
    run_with_ledger(*ledger, [&](const LedgerOptions* ledger_options) {
      result = run_corners(request, ledger_options, &log_failure, stream ? &*stream : nullptr);
    });
    if (!is_root()) return;  // rank 0 writes the result and the table (docs/design.md §5c)
    if (!args->table.empty() && !stream)
      write_corner_csv(args->table, result["episode_results"], "--table");
    if (!args->quiet) print_summary(args->common, corner_table(result));
    write_json_result(args->common, result);  // on its own disk, whatever the log folder's
    if (log_failure) throw InputError(*log_failure + " (the result is complete; the logs are not)");
  });
}

}  // namespace mslsim::tools
