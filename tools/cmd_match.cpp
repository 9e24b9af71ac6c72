#include <iomanip>
#include <sstream>

#include "tools/commands.h"
#include "matches/match/match_log.h"

#include "matches/config/default_team.h"
#include "matches/match/match_runner.h"
#include "tools/command_requests.h"
#include "matches/refbox/refbox_export.h"

namespace mslsim::tools {

void add_match_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("match", "one full match of two halves between two teams");
  auto args = std::make_shared<MatchArgs>();
  MatchArgs& a = *args;
  add_common_options(*cmd, a.common, false);  // one match runs on one thread: no --threads
  cmd->add_option("--home", a.home, "home team: a preset name or a team file")
      ->capture_default_str();
  cmd->add_option("--away", a.away, "away team: a preset name or a team file")
      ->capture_default_str();
  cmd->add_option("--half-duration", a.half_duration,
                  "simulated seconds per half (default: referee.half_duration)")
      ->check(greater_than(0.0));
  cmd->add_flag("--quiet", a.quiet, "no progress line and no summary");
  cmd->add_option("--log", a.log,
                  "write the match log (" + std::string(kLogSchema) +
                      " JSON Lines; gzip when FILE ends in .gz) to FILE")
      ->type_name("FILE");
  auto refbox_log = std::make_shared<std::string>();
  auto refbox = std::make_shared<refbox::ExportOptions>();
  cmd->add_option(
         "--refbox-log", *refbox_log,
         "also write the match as a RefBox match-log zip of each team's belief (docs/refbox.md)")
      ->type_name("F.zip");
  cmd->add_option("--refbox-rate", refbox->rate_hz,
                  "worldstates a second per team in the RefBox log")
      ->check(within(10.0, 100.0))
      ->capture_default_str();
  cmd->add_option("--refbox-epoch-ms", refbox->epoch0_ms,
                  "the RefBox log's timestamp (epoch ms) of simulated t = 0")
      ->check(at_least(0.0))
      ->capture_default_str();
  cmd->callback([=] {
    MatchRequest request = match_request(*args);
    std::optional<refbox::BeliefRecorder> recorder;
    if (!refbox_log->empty()) {
      recorder.emplace(args->home, args->away, *refbox);
      request.on_tick = [&recorder](const MatchLoop& loop) { recorder->see(loop); };
    }
    const nlohmann::json result = play_match(request);
    if (recorder) {
      recorder->result().set_names(
          {result["home"].get<std::string>(), result["away"].get<std::string>()});
      recorder->result().write(*refbox_log, refbox::timed_name(refbox->epoch0_ms));
    }
    std::ostringstream line;
    line << std::fixed << std::setprecision(1) << "home " << result["home"].get<std::string>()
         << " " << result["score"]["home"] << " - " << result["score"]["away"] << " "
         << result["away"].get<std::string>() << " away  (" << result["simulated_s"].get<double>()
         << " s simulated in " << result["timing"]["wall_s"].get<double>() << " s)\n";
    if (!args->quiet) print_summary(args->common, line.str());
    write_json_result(args->common, result);
  });
}

}  // namespace mslsim::tools
