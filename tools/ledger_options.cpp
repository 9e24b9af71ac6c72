#include "tools/ledger_options.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <iostream>

#include "matches/batch/mpi_ranks.h"
#include "matches/plugin/plugin_guard.h"
#include "tools/commands.h"

namespace mslsim::tools {

namespace {

std::atomic<int> stop_signal{0};  // lock-free: safe to store from a signal handler
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void on_stop_signal(int sig) {
  stop_signal.store(sig);
  static const char msg[] =
      "\nmslsim: stopping: the running pieces finish and are recorded (a second signal quits at "
      "once)\n";
  const ssize_t ignored = ::write(STDERR_FILENO, msg, sizeof msg - 1);
  (void)ignored;
}

// SIGINT and SIGTERM set the stop flag while this lives; each is back to its default after the
// first one (SA_RESETHAND), so a second signal ends the process.
class StopSignals {
 public:
  StopSignals() {
    stop_signal.store(0);
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESETHAND;
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~StopSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  struct sigaction old_int_ {
  }, old_term_{};
};

}  // namespace

void add_ledger_options(CLI::App& cmd, LedgerCli& o) {
  auto* ledger =
      cmd.add_option("--ledger", o.path,
                     "record every finished piece in this SQLite file, so that a killed or stopped "
                     "batch can be resumed (docs/ledger.md)")
          ->type_name("F.sqlite");
  cmd.add_flag("--resume", o.resume,
               "continue the batch of an existing --ledger (the same command and arguments)")
      ->needs(ledger);
}

std::string resume_command() {
  std::vector<std::string> args = process_arguments();
  if (std::find(args.begin(), args.end(), "--resume") == args.end()) args.emplace_back("--resume");
  return shell_command(args);
}

void run_with_ledger(const LedgerCli& o, const std::function<void(const LedgerOptions*)>& body,
                     const std::string& stopped_note) {
  if (o.path.empty()) {
    body(nullptr);
    return;
  }
  if (!is_root()) {  // another MPI rank: rank 0 alone keeps the ledger and hears the stop signals
    const LedgerOptions options{o.path, o.resume, nullptr};
    body(&options);
    return;
  }
  const StopSignals signals;
  // A plugin that crashes ends the run (matches/plugin/plugin_guard.h): its line says what is kept.
  set_plugin_crash_advice("finished pieces are kept in the ledger '" + o.path +
                          "': fix the plugin and rerun with --resume: " + resume_command());
  const LedgerOptions options{o.path, o.resume, [] { return stop_signal.load() != 0; }};
  try {
    body(&options);
  } catch (const BatchStopped& e) {
    const int sig = stop_signal.load();
    std::cerr << "mslsim: " << e.what() << " (stopped by "
              << (sig == SIGTERM ? "SIGTERM" : "SIGINT") << ")\n"
              << "mslsim: resume with: " << resume_command() << "\n";
    if (!stopped_note.empty()) std::cerr << "mslsim: " << stopped_note << "\n";
    throw CommandExit{128 + (sig ? sig : SIGINT)};
  }
}

}  // namespace mslsim::tools
