// Placeholder until this command lands; it says so instead of pretending to work.
#include "tools/commands.h"

namespace mslsim::tools {

void add_solve_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("solve", "invert the impact model and plan trajectories (not built yet)");
  cmd->allow_extras();
  cmd->callback([] { throw std::runtime_error("'solve' is not built yet in this version of mslsim"); });
}

}  // namespace mslsim::tools
