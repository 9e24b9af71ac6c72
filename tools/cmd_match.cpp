#include <iomanip>
#include <sstream>

#include "tools/commands.h"

#include "matches/config/default_team.h"
#include "matches/match/match_log.h"
#include "matches/match/match_runner.h"

namespace mslsim::tools {

void add_match_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("match", "one full match of two halves between two teams");
  auto options = std::make_shared<CommonOptions>();
  add_common_options(*cmd, *options, false);  // one match runs on one thread: no --threads
  auto home = std::make_shared<std::string>(kDefaultTeam);
  auto away = std::make_shared<std::string>(kDefaultTeam);
  auto half = std::make_shared<double>(0.0);
  auto log = std::make_shared<std::string>();
  cmd->add_option("--home", *home, "home team: a preset name or a team file")->capture_default_str();
  cmd->add_option("--away", *away, "away team: a preset name or a team file")->capture_default_str();
  cmd->add_option("--half-duration", *half, "simulated seconds per half (default: referee.half_duration)")
      ->check(greater_than(0.0));
  auto quiet = std::make_shared<bool>(false);
  cmd->add_flag("--quiet", *quiet, "no progress line and no summary");
  cmd->add_option("--log", *log, "write the match log (" + std::string(kLogSchema) + " JSON Lines; gzip when FILE ends in .gz) to FILE")->type_name("FILE");
  cmd->callback([=] {
    Config config = resolve_config(*options);
    if (*half > 0) config.set_value("referee.half_duration", *half, "--half-duration");
    MatchRequest request{config, options->seed, *home, *away, std::nullopt};
    if (!log->empty()) request.log_path = *log;
    request.progress = !*quiet;
    const nlohmann::json result = play_match(request);
    std::ostringstream line;
    line << std::fixed << std::setprecision(1) << "home " << result["home"].get<std::string>() << " "
         << result["score"]["home"] << " - " << result["score"]["away"] << " " << result["away"].get<std::string>()
         << " away  (" << result["simulated_s"].get<double>() << " s simulated in "
         << result["timing"]["wall_s"].get<double>() << " s)\n";
    if (!*quiet) print_summary(*options, line.str());
    write_json_result(*options, result);
  });
}

}  // namespace mslsim::tools
