// Placeholder until this command lands; it says so instead of pretending to work.
#include "tools/commands.h"

namespace mslsim::tools {

void add_sweep_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("sweep", "a grid of configuration values over paired corner episodes (not built yet)");
  cmd->allow_extras();
  cmd->callback([] { throw std::runtime_error("'sweep' is not built yet in this version of mslsim"); });
}

}  // namespace mslsim::tools
