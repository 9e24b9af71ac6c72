// Placeholder until this command lands; it says so instead of pretending to work.
#include "tools/commands.h"

namespace mslsim::tools {

void add_match_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("match", "one full match between two teams (not built yet)");
  cmd->allow_extras();
  cmd->callback([] { throw std::runtime_error("'match' is not built yet in this version of mslsim"); });
}

}  // namespace mslsim::tools
