#include <atomic>
#include <csignal>
#include <cstdlib>
#include <iostream>

#include <unistd.h>

#include "tools/commands.h"

#include "matches/tournament.h"
#include "matches/tournament_standings.h"

namespace mslsim::tools {

namespace {

// The signal that asked the tournament to stop (0: none). Games already running finish and
// reach the ledger; no new game starts.
std::atomic<int> stop_signal{0};  // lock-free: safe to store from a signal handler
static_assert(std::atomic<int>::is_always_lock_free);
void on_stop_signal(int sig) {
  stop_signal.store(sig);
  static const char msg[] = "\nmslsim: stopping: the running games finish and are kept (a second signal quits at once)\n";
  const ssize_t ignored = ::write(STDERR_FILENO, msg, sizeof msg - 1);
  (void)ignored;
}

// SIGINT and SIGTERM stop the tournament cleanly while it lives; the old handlers come back after.
class StopSignals {
 public:
  StopSignals() {
    stop_signal.store(0);
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESETHAND;  // a second signal ends the process at once
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~StopSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  struct sigaction old_int_ {}, old_term_ {};
};

std::string shell_quoted(const std::string& s) {
  if (s.find_first_of(" \t'\"[]*?$\\;&|<>()") == std::string::npos && !s.empty()) return s;
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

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
  auto ledger = std::make_shared<std::string>();
  auto resume = std::make_shared<bool>(false);
  auto log_dir = std::make_shared<std::string>();
  auto quiet = std::make_shared<bool>(false);
  cmd->add_option("--teams", *teams, "the teams, comma-separated: preset names or team files")
      ->required()
      ->delimiter(',')
      ->type_name("A,B,..");
  cmd->add_option("--vary", *vary,
                  "agents.KEY=V1,V2,..: every team becomes one variant per value, NAME[KEY=V] (repeatable: a grid)")
      ->type_name("KEY=V1,V2");
  cmd->add_option("--games", *games, "games of every ordered pair (both orders of a game share its seed)")
      ->required()
      ->check(at_least(1.0));
  cmd->add_option("--half-duration", *half, "simulated seconds per half (default: referee.half_duration)")
      ->check(greater_than(0.0));
  cmd->add_option("--ledger", *ledger, "keep every finished game in this SQLite file (crash-safe)")->type_name("FILE");
  cmd->add_flag("--resume", *resume, "continue the tournament kept in --ledger");
  cmd->add_option("--log-dir", *log_dir, "write one mslsim.log/1 log per game into DIR (and index.jsonl)")
      ->type_name("DIR");
  cmd->add_flag("--quiet", *quiet, "no progress lines and no tables");
  cmd->callback([=] {
    TournamentRequest request;
    request.config = resolve_config(*options);
    if (*half > 0) request.config.set_value("referee.half_duration", *half, "--half-duration");
    request.seed = options->seed;
    request.teams = *teams;
    for (const auto& v : *vary) request.vary.push_back(parse_vary(v, request.config));
    request.games = *games;
    request.threads = thread_count(*options);
    if (!log_dir->empty()) request.log_dir = *log_dir;
    if (!ledger->empty()) request.ledger = *ledger;
    request.resume = *resume;
    request.progress = !*quiet;
    request.stop_requested = [] { return stop_signal.load() != 0; };
    nlohmann::json result;
    {
      const StopSignals signals;
      result = run_tournament(request);
    }
    if (!*quiet) std::cerr << standings_table(result);
    if (!result["complete"].get<bool>()) {
      std::cerr << "tournament stopped: " << result["games_played"] << " of " << result["games_total"] << " games played";
      if (request.ledger) {
        std::string team_list;
        for (std::size_t i = 0; i < teams->size(); ++i) team_list += (i ? "," : "") + (*teams)[i];
        std::string again = "mslsim tournament --teams " + shell_quoted(team_list);
        for (const auto& v : *vary) again += " --vary " + shell_quoted(v);
        again += " --games " + std::to_string(*games);
        if (*half > 0) again += " --half-duration " + nlohmann::json(*half).dump();
        for (const auto& c : options->config_files) again += " --config " + shell_quoted(c);
        for (const auto& s : options->sets) again += " --set " + shell_quoted(s);
        again += " --seed " + std::to_string(options->seed) + " --ledger " + shell_quoted(*ledger) + " --resume";
        if (!log_dir->empty()) again += " --log-dir " + shell_quoted(*log_dir);
        if (options->threads > 0) again += " --threads " + std::to_string(options->threads);
        if (!options->json_out.empty()) again += " --json " + shell_quoted(options->json_out);
        if (*quiet) again += " --quiet";
        std::cerr << " and kept in " << *ledger << "; resume with:\n  " << again << "\n";
      } else {
        std::cerr << "; without --ledger nothing is kept\n";
      }
      std::cerr << std::flush;
      std::exit(128 + (stop_signal.load() ? stop_signal.load() : SIGINT));
    }
    if (options->json_out.empty()) {
      nlohmann::json brief = result;
      brief.erase("game_results");
      std::cout << brief.dump(2) << "\n";
    }
    write_json_result(*options, result);
  });
}

}  // namespace mslsim::tools
