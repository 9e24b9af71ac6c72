#include "tools/commands.h"

#include "matches/batch/ledger.h"
#include "matches/tournament/tournament_ledger.h"
#include "matches/tournament/tournament_standings.h"

namespace mslsim::tools {

void add_standings_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("standings",
                                 "the standings of a tournament ledger, finished or still being "
                                 "written, from its games table");
  auto path = std::make_shared<std::string>();
  auto options = std::make_shared<CommonOptions>();
  cmd->add_option("LEDGER", *path, "the tournament's --ledger file")
      ->required()
      ->type_name("LEDGER");
  cmd->add_option("--config", options->config_files,
                  "JSON configuration file(s) (tournament.rating_prior_draws)")
      ->type_name("FILE");
  cmd->add_option("--set", options->sets, "override one key: dotted.key=value (repeatable)")
      ->type_name("KEY=VALUE");
  cmd->add_option("--json", options->json_out, "write the standings as JSON to FILE ('-' = stdout)")
      ->type_name("FILE");
  cmd->callback([=] {
    const Config config = resolve_config(*options);
    // The ledger's identity (refused, naming the file, when missing, foreign or corrupt) names
    // the entrants in their order, those without a finished game too; the games table holds the
    // games finished so far.
    const VerifiedGames verified = read_verified_games(*path);
    const LedgerSnapshot& ledger = verified.ledger;
    const std::string command = ledger.identity.value("command", "");
    if (command != "tournament")
      throw InputError("ledger '" + *path + "': not a tournament's (it keeps a " + command +
                       " batch)");
    const std::vector<nlohmann::json>& games = verified.games;
    std::vector<std::string> names;
    for (const auto& t : ledger.identity["teams"]) names.push_back(t["name"]);
    nlohmann::json s =
        tournament_standings(names, games, config.number("tournament.rating_prior_draws"));
    nlohmann::json result = {
        {"schema", "mslsim.standings/1"}, {"ledger", *path}, {"teams", ledger.identity["teams"]}};
    result.update(s);
    std::string text = *path + ": " + result["games_played"].dump() + " games played";
    if (result["games_failed"].get<int>() > 0)
      text += ", " + result["games_failed"].dump() + " failed";
    print_summary(*options, text + "\n" + standings_table(result));
    write_json_result(*options, result);
  });
}

}  // namespace mslsim::tools
