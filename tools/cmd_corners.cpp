// Placeholder until this command lands; it says so instead of pretending to work.
#include "tools/commands.h"

namespace mslsim::tools {

void add_corners_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("corners", "the corner benchmark: push versus ball handling (not built yet)");
  cmd->allow_extras();
  cmd->callback([] { throw std::runtime_error("'corners' is not built yet in this version of mslsim"); });
}

}  // namespace mslsim::tools
