#include <filesystem>

#include "tools/commands.h"

#include "matches/batch/ledger.h"
#include "matches/batch/mpi_ranks.h"
#include "matches/match/match_log.h"
#include "matches/refbox/refbox_export.h"
#include "matches/tournament/tournament.h"
#include "matches/tournament/tournament_standings.h"
#include "tools/command_requests.h"
#include "tools/ledger_options.h"

namespace mslsim::tools {

namespace {

// A game's RefBox log: what each team believed, written to DIR/<game log's stem>.zip.
class RefboxGameLog final : public GameWatcher {
 public:
  RefboxGameLog(const std::string& home, const std::string& away, std::string path,
                const refbox::ExportOptions& o)
      : recorder_(home, away, o), path_(std::move(path)), epoch_ms_(o.epoch0_ms) {}
  void see(const MatchLoop& loop) override { recorder_.see(loop); }
  void finish() override { recorder_.result().write(path_, refbox::timed_name(epoch_ms_)); }

 private:
  refbox::BeliefRecorder recorder_;
  std::string path_;
  std::int64_t epoch_ms_;
};

}  // namespace

void add_tournament_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "tournament",
      "a round robin of full matches: every ordered pair of teams plays --games N; standings with "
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
                  "agents.KEY=V1,V2,..: every team becomes one variant per value, NAME[KEY=V], the "
                  "value its own "
                  "(repeatable: a grid)")
      ->type_name("KEY=V1,V2");
  cmd->add_option("--games", a.games,
                  "games of every ordered pair (both orders of a game share its seed)")
      ->required()
      ->check(at_least(1.0));
  cmd->add_option("--half-duration", a.half_duration,
                  "simulated seconds per half (default: referee.half_duration)")
      ->check(greater_than(0.0));
  cmd->add_option(
         "--log-dir", a.log_dir,
         "write one " + std::string(kLogSchema) + " log per game into DIR (and index.jsonl)")
      ->type_name("DIR");
  auto refbox_dir = std::make_shared<std::string>();
  auto refbox = std::make_shared<refbox::ExportOptions>();
  cmd->add_option(
         "--refbox-log-dir", *refbox_dir,
         "write one RefBox match-log zip per game (each team's belief) into DIR (docs/refbox.md)")
      ->type_name("DIR");
  cmd->add_option("--refbox-rate", refbox->rate_hz,
                  "worldstates a second per team in the RefBox logs")
      ->check(within(10.0, 100.0))
      ->capture_default_str();
  cmd->add_flag("--log-gz", a.log_gz,
                "--log-dir's logs gzip-compressed (game_K_HOME_vs_AWAY.log.gz)");
  cmd->add_flag("--quiet", a.quiet, "no progress lines and no tables");
  cmd->add_flag("--no-games", a.no_games,
                "leave game_results out of the result: the games go to --ledger as they finish and "
                "memory stays flat in --games");
  add_ledger_options(*cmd, *ledger);
  cmd->callback([=] {
    TournamentRequest request = tournament_request(*args);
    if (args->no_games && ledger->path.empty())
      throw InputError("--no-games needs --ledger: the games would be lost");
    if (!refbox_dir->empty()) {
      std::error_code ec;
      std::filesystem::create_directories(*refbox_dir, ec);
      if (ec)
        throw InputError("--refbox-log-dir: cannot create '" + *refbox_dir + "': " + ec.message());
      const std::string dir = *refbox_dir;
      const refbox::ExportOptions o = *refbox;
      request.watch_game = [dir, o](const std::string& home, const std::string& away,
                                    const std::string& stem) {
        return std::make_unique<RefboxGameLog>(
            home, away, (std::filesystem::path(dir) / (stem + ".zip")).string(), o);
      };
    }
    nlohmann::json result;
    std::optional<std::string> log_failure;
    const std::string so_far =
        "the standings so far: " +
        shell_command({process_arguments().front(), "standings", ledger->path});
    run_with_ledger(
        *ledger,
        [&](const LedgerOptions* ledger_options) {
          result = run_tournament(request, ledger_options, &log_failure);
        },
        so_far);
    if (!is_root()) return;  // rank 0 writes the result and the tables (docs/design.md §5c)
    if (!args->quiet) print_summary(args->common, standings_table(result));
    write_json_result(args->common, result);  // on its own disk, whatever the log folder's
    if (log_failure) throw InputError(*log_failure + " (the result is complete; the logs are not)");
  });
}

}  // namespace mslsim::tools
