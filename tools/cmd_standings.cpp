#include <set>

#include "tools/commands.h"

#include "matches/tournament_ledger.h"
#include "matches/tournament_standings.h"

namespace mslsim::tools {

void add_standings_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "standings", "the standings of a tournament ledger, finished or still being written, from its games table");
  auto path = std::make_shared<std::string>();
  auto options = std::make_shared<CommonOptions>();
  cmd->add_option("LEDGER", *path, "the tournament's --ledger file")->required()->type_name("LEDGER");
  cmd->add_option("--config", options->config_files, "JSON configuration file(s) (tournament.rating_prior_draws)")
      ->type_name("FILE");
  cmd->add_option("--set", options->sets, "override one key: dotted.key=value (repeatable)")->type_name("KEY=VALUE");
  cmd->add_option("--json", options->json_out, "write the standings as JSON to FILE ('-' = stdout)")->type_name("FILE");
  cmd->callback([=] {
    const Config config = resolve_config(*options);
    const std::vector<nlohmann::json> games = read_ledger_games(*path);
    std::set<std::string> names;
    for (const auto& g : games) {
      names.insert(g.value("home", ""));
      names.insert(g.value("away", ""));
    }
    nlohmann::json s = tournament_standings({names.begin(), names.end()}, games,
                                            config.number("tournament.rating_prior_draws"));
    nlohmann::json result = {{"schema", "mslsim.standings/1"}, {"ledger", *path}};
    result.update(s);
    std::string text = *path + ": " + result["games_played"].dump() + " games played";
    if (result["games_failed"].get<int>() > 0) text += ", " + result["games_failed"].dump() + " failed";
    print_summary(*options, text + "\n" + standings_table(result));
    write_json_result(*options, result);
  });
}

}  // namespace mslsim::tools
