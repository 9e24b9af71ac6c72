// mslsim: the command line (DESIGN §5). Exit 0 on success, 2 on bad usage, configuration or
// input (the message names the flag, key, file or line), 1 on an internal failure.
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "matches/config.h"
#include "tools/commands.h"

int main(int argc, char** argv) {
  CLI::App app{
      "mslsim: a fast, deterministic RoboCup Middle-Size-League simulator and strategy benchmark.\n"
      "Two five-robot teams on a Box2D field, an MSL referee, and agents that run the full role /\n"
      "skill-selector stack with the push action of 'Pushing Further' (TU/e, 2013).",
      "mslsim"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "mslsim 0.1.0");
  app.fallthrough(false);

  mslsim::tools::add_corners_command(app);
  mslsim::tools::add_match_command(app);
  mslsim::tools::add_sweep_command(app);
  mslsim::tools::add_merge_command(app);
  mslsim::tools::add_tournament_command(app);
  mslsim::tools::add_standings_command(app);
  mslsim::tools::add_experiment_command(app);
  mslsim::tools::add_solve_command(app);
  mslsim::tools::add_bench_command(app);
  mslsim::tools::add_render_command(app);
  mslsim::tools::add_config_command(app);

  std::string names;
  bool known = false;
  for (const auto* sub : app.get_subcommands({})) {
    names += (names.empty() ? "" : ", ") + sub->get_name();
    known = known || (argc > 1 && sub->get_name() == argv[1]);
  }
  if (argc > 1 && argv[1][0] != '-' && !known) {
    std::cerr << "mslsim: error: unknown command '" << argv[1] << "' (commands: " << names << ")\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);  // prints the message and usage hint
    return 2;
  } catch (const mslsim::InputError& e) {
    std::cerr << "mslsim: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "mslsim: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
