// Placeholder until this command lands; it says so instead of pretending to work.
#include "tools/commands.h"

namespace mslsim::tools {

void add_experiment_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("experiment", "the thesis' experiments: cor, push-accuracy (not built yet)");
  cmd->allow_extras();
  cmd->callback([] { throw std::runtime_error("'experiment' is not built yet in this version of mslsim"); });
}

}  // namespace mslsim::tools
