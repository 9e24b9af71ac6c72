// mslsim: the command line (docs/design.md §5). Exit 0 on success, 2 on bad usage, configuration or
// input (the message names the flag, key, file or line), 1 on an internal failure.
#include <cstdio>
#include <exception>
#include <iostream>
#include <sstream>
#include <string>

#include <CLI/CLI.hpp>

#include "matches/config/config.h"
#include "matches/batch/mpi_ranks.h"
#include "matches/version.h"
#include "tools/commands.h"
#include "tools/output_file.h"

namespace {

// The commands whose work is shared among MPI ranks (docs/design.md §5c); any other would run once
// per rank.
bool shares_among_ranks(const std::string& command) {
  return command == "corners" || command == "sweep" || command == "tournament";
}

// The command line; its own messages go to `out` and `err` (held back on MPI ranks other than 0).
int run(int argc, char** argv, const mslsim::MpiSession& session, std::ostream& out,
        std::ostream& err) {
  CLI::App app{
      "mslsim: a fast, deterministic RoboCup Middle-Size-League simulator and strategy benchmark.\n"
      "Two five-robot teams on a Box2D field, an MSL referee, and agents that run the full role /\n"
      "skill-selector stack with the push action of 'Pushing Further' (TU/e, 2013).",
      "mslsim"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "mslsim " + std::string(mslsim::mslsim_version()));
  app.fallthrough(false);

  mslsim::tools::add_corners_command(app);
  mslsim::tools::add_match_command(app);
  mslsim::tools::add_sweep_command(app);
  mslsim::tools::add_tune_command(app);
  mslsim::tools::add_learn_command(app);
  mslsim::tools::add_merge_command(app);
  mslsim::tools::add_analyze_command(app);
  mslsim::tools::add_tournament_command(app);
  mslsim::tools::add_standings_command(app);
  mslsim::tools::add_experiment_command(app);
  mslsim::tools::add_solve_command(app);
  mslsim::tools::add_bench_command(app);
  mslsim::tools::add_render_command(app);
  mslsim::tools::add_replay_command(app);
  mslsim::tools::add_kpis_command(app);
  mslsim::tools::add_export_command(app);
  mslsim::tools::add_report_command(app);
  mslsim::tools::add_config_command(app);

  std::string names;
  bool known = false;
  for (const auto* sub : app.get_subcommands({})) {
    names += (names.empty() ? "" : ", ") + sub->get_name();
    known = known || (argc > 1 && sub->get_name() == argv[1]);
  }
  if (argc > 1 && argv[1][0] != '-' && !known) {
    err << "mslsim: error: unknown command '" << argv[1] << "' (commands: " << names << ")\n";
    return 2;
  }
  const std::string who = mslsim::rank_prefix();  // "" alone and on rank 0
  if (session.refusal()) {
    err << "mslsim: error: " << who << *session.refusal() << "\n";
    return 2;
  }
  if (mslsim::process_ranks() > 1 && !(argc > 1 && shares_among_ranks(argv[1]))) {
    if (mslsim::is_root())
      err << "mslsim: error: under mpirun only corners, sweep and tournament share their work "
             "among the ranks; "
             "run this without mpirun\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
    if (&out == &std::cout) mslsim::tools::check_standard_output("");  // a full device is an error
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e, out, err);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e, out, err);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e, out, err);
  } catch (const CLI::ParseError& e) {
    app.exit(e, out, err);  // prints the message and usage hint
    return 2;
  } catch (const mslsim::tools::CommandExit& e) {
    return e.code;
  } catch (const mslsim::InputError& e) {
    err << "mslsim: error: " << who << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    err << "mslsim: internal error: " << who << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  mslsim::MpiSession session(argc, argv);  // MPI_Init only when started by mpirun or srun
  if (mslsim::is_root()) return session.exit(run(argc, argv, session, std::cout, std::cerr));
  // Another rank: its messages wait, so that a failure every rank meets (bad input) is told once,
  // by rank 0; a rank's own failure is told by it (MpiSession::exit).
  std::ostringstream out, err;
  const int code = run(argc, argv, session, out, err);
  return session.exit(code, err.str());
}
