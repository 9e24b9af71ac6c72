// --ledger F and --resume of the batch commands (corners, sweep, tournament; docs/design.md §5b,
// docs/ledger.md) and their clean stop: with a ledger, SIGINT or SIGTERM stops handing out
// pieces, the running ones finish and are recorded, the ledger is flushed, the exact command to
// resume is printed on stderr and the command exits with 128 + the signal (130 for SIGINT, 143
// for SIGTERM). A second signal ends the process at once (the ledger is safe either way).
// Under MPI ranks only rank 0 catches them (it alone hands out pieces and keeps the ledger); the
// other ranks keep the default, so that mpirun's SIGTERM ends them.
#pragma once

#include <functional>
#include <string>

#include <CLI/CLI.hpp>

#include "matches/batch/batch_ledger.h"

namespace mslsim::tools {

struct LedgerCli {
  std::string path;
  bool resume = false;
};

void add_ledger_options(CLI::App& cmd, LedgerCli& options);

// Runs `body` with the ledger's options (nullptr without --ledger), with the stop signals caught
// while it runs. A stopped batch (BatchStopped) is reported (with `stopped_note` after the resume
// command, when given) and ends in CommandExit.
void run_with_ledger(const LedgerCli& options,
                     const std::function<void(const LedgerOptions*)>& body,
                     const std::string& stopped_note = {});

// The command line that continues this process's batch: its own arguments with --resume.
std::string resume_command();

}  // namespace mslsim::tools
