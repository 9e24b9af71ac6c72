// Placeholder until this command lands; it says so instead of pretending to work.
#include "tools/commands.h"

namespace mslsim::tools {

void add_merge_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("merge", "combine shard results into the unsharded result (not built yet)");
  cmd->allow_extras();
  cmd->callback([] { throw std::runtime_error("'merge' is not built yet in this version of mslsim"); });
}

}  // namespace mslsim::tools
