#include "tools/commands.h"
#include "tools/ledger_options.h"

#include "matches/corners/corner_benchmark.h"
#include "matches/config/default_team.h"
#include "matches/batch/mpi_ranks.h"
#include "tools/corner_options.h"

namespace mslsim::tools {

void add_corners_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "corners",
      "the corner benchmark: paired active-corner episodes, push versus ball handling (receive, turn, shoot)");
  auto options = std::make_shared<CommonOptions>();
  add_common_options(*cmd, *options);
  auto strategies = std::make_shared<std::vector<std::string>>();
  auto episodes = std::make_shared<int>(100);
  auto shard = std::make_shared<std::string>("1/1");
  auto log_dir = std::make_shared<std::string>();
  auto home = std::make_shared<std::string>(kDefaultTeam);
  auto away = std::make_shared<std::string>(kDefaultTeam);
  auto quiet = std::make_shared<bool>(false);
  auto decide = std::make_shared<std::string>();
  auto trace = std::make_shared<bool>(false);
  auto ledger = std::make_shared<LedgerCli>();
  cmd->add_option("--strategy", *strategies, "strategies, comma-separated: push, handle, auto (default all)")
      ->delimiter(',')
      ->check(CLI::IsMember({"push", "handle", "auto"}));
  cmd->add_option("--episodes", *episodes, "situations; each is played once per strategy (paired)")
      ->check(at_least(0.0))
      ->capture_default_str();
  cmd->add_option("--shard", *shard, "run the K-th of N interleaved slices of the episodes")->capture_default_str();
  cmd->add_option("--log-dir", *log_dir, "write one mslsim.log/2 log per episode into DIR, and DIR/index.jsonl")->type_name("DIR");
  auto log_gz = std::make_shared<bool>(false);
  auto log_only = std::make_shared<std::string>();
  cmd->add_flag("--log-gz", *log_gz, "--log-dir's logs gzip-compressed (corner_K_STRATEGY.log.gz)");
  cmd->add_option("--log-only", *log_only,
                  "keep only these logs: KEY=VALUE,... with keys strategy, outcome, chosen (e.g. outcome=goal,strategy=push)")
      ->type_name("FILTER");
  cmd->add_option("--home", *home, "the attacking team (preset or team file)")->capture_default_str();
  cmd->add_option("--away", *away, "the defending team (preset or team file)")->capture_default_str();
  cmd->add_option("--decide", *decide,
                  "when the corner play is decided: taker (at the taker after START, one positioning for "
                  "both plays) or setup (before START, each play positioned its own way); "
                  "--set agents.set_play.corner_decide=X, default taker")
      ->check(CLI::IsMember({"setup", "taker"}));
  cmd->add_flag("--trace", *trace,
               "each episode record carries what happened after START: the kick, whether the receiver "
               "reached the pass first, how the ball left its push, the last touch");
  cmd->add_flag("--quiet", *quiet, "no progress line and no table");
  add_ledger_options(*cmd, *ledger);
  cmd->callback([=] {
    CornerRequest request;
    request.config = resolve_config(*options);
    if (!decide->empty()) request.config.set_value("agents.set_play.corner_decide", *decide, "--decide");
    request.seed = options->seed;
    request.episodes = *episodes;
    if (!strategies->empty()) request.strategies = parse_corner_strategies(*strategies);
    request.home = *home;
    request.away = *away;
    request.threads = thread_count(*options);
    request.shard = parse_shard(*shard);
    if (!log_dir->empty()) request.log_dir = *log_dir;
    set_log_options(request, *log_gz, *log_only);
    request.progress = !*quiet;
    request.trace = *trace;
    nlohmann::json result;
    run_with_ledger(*ledger, [&](const LedgerOptions* ledger_options) { result = run_corners(request, ledger_options); });
    if (!is_root()) return;  // rank 0 writes the result and the table (docs/design.md §5c)
    if (!*quiet) print_summary(*options, corner_table(result));
    write_json_result(*options, result);
  });
}

}  // namespace mslsim::tools
