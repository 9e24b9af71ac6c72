#include "tools/commands.h"
#include "tools/ledger_options.h"

#include "matches/corners/corner_benchmark.h"
#include "matches/config/default_team.h"
#include "matches/batch/mpi_ranks.h"
#include "tools/command_requests.h"

namespace mslsim::tools {

void add_corners_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "corners",
      "the corner benchmark: paired active-corner episodes, push versus ball handling (receive, turn, shoot)");
  auto args = std::make_shared<CornersArgs>();
  CornersArgs& a = *args;
  add_common_options(*cmd, a.common);
  auto ledger = std::make_shared<LedgerCli>();
  cmd->add_option("--strategy", a.strategies, "strategies, comma-separated: push, handle, auto (default all)")
      ->delimiter(',')
      ->check(CLI::IsMember({"push", "handle", "auto"}));
  cmd->add_option("--episodes", a.episodes, "situations; each is played once per strategy (paired)")
      ->check(at_least(0.0))
      ->capture_default_str();
  cmd->add_option("--shard", a.shard, "run the K-th of N interleaved slices of the episodes")->capture_default_str();
  cmd->add_option("--log-dir", a.log_dir, "write one mslsim.log/2 log per episode into DIR, and DIR/index.jsonl")->type_name("DIR");
  cmd->add_flag("--log-gz", a.log_gz, "--log-dir's logs gzip-compressed (corner_K_STRATEGY.log.gz)");
  cmd->add_option("--log-only", a.log_only,
                  "keep only these logs: KEY=VALUE,... with keys strategy, outcome, chosen (e.g. outcome=goal,strategy=push)")
      ->type_name("FILTER");
  cmd->add_option("--home", a.home, "the attacking team (preset or team file)")->capture_default_str();
  cmd->add_option("--away", a.away, "the defending team (preset or team file)")->capture_default_str();
  cmd->add_option("--decide", a.decide,
                  "when the corner play is decided: taker (at the taker after START, one positioning for "
                  "both plays) or setup (before START, each play positioned its own way); "
                  "--set agents.set_play.corner_decide=X, default taker")
      ->check(CLI::IsMember({"setup", "taker"}));
  cmd->add_flag("--trace", a.trace,
               "each episode record carries what happened after START: the kick, whether the receiver "
               "reached the pass first, how the ball left its push, the last touch");
  cmd->add_flag("--quiet", a.quiet, "no progress line and no table");
  add_ledger_options(*cmd, *ledger);
  cmd->callback([=] {
    const CornerRequest request = corners_request(*args);
    nlohmann::json result;
    run_with_ledger(*ledger, [&](const LedgerOptions* ledger_options) { result = run_corners(request, ledger_options); });
    if (!is_root()) return;  // rank 0 writes the result and the table (docs/design.md §5c)
    if (!args->quiet) print_summary(args->common, corner_table(result));
    write_json_result(args->common, result);
  });
}

}  // namespace mslsim::tools
