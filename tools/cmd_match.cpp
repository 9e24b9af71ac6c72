#include <sstream>

#include "tools/commands.h"

#include "matches/config/default_team.h"
#include "matches/match/match_runner.h"
#include "tools/command_requests.h"

namespace mslsim::tools {

void add_match_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("match", "one full match of two halves between two teams");
  auto args = std::make_shared<MatchArgs>();
  MatchArgs& a = *args;
  add_common_options(*cmd, a.common, false);  // one match runs on one thread: no --threads
  cmd->add_option("--home", a.home, "home team: a preset name or a team file")->capture_default_str();
  cmd->add_option("--away", a.away, "away team: a preset name or a team file")->capture_default_str();
  cmd->add_option("--half-duration", a.half_duration, "simulated seconds per half (default: referee.half_duration)")
      ->check(greater_than(0.0));
  cmd->add_flag("--quiet", a.quiet, "no progress line and no summary");
  cmd->add_option("--log", a.log, "write the match log (mslsim.log/2 JSON Lines; gzip when FILE ends in .gz) to FILE")->type_name("FILE");
  cmd->callback([=] {
    const nlohmann::json result = play_match(match_request(*args));
    std::ostringstream line;
    line << result["home"].get<std::string>() << " " << result["score"]["home"] << " - " << result["score"]["away"]
         << " " << result["away"].get<std::string>() << "  (" << result["simulated_s"].get<double>()
         << " s simulated in " << result["timing"]["wall_s"].get<double>() << " s)\n";
    if (!args->quiet) print_summary(args->common, line.str());
    write_json_result(args->common, result);
  });
}

}  // namespace mslsim::tools
