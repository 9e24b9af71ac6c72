#include "matches/plugin/plugin_guard.h"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cstddef>
#include <memory>
#include <mutex>
#include <vector>

namespace mslsim {

namespace {

constexpr std::array<int, 5> kGuardedSignals = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};

// The thread's innermost plugin call (nullptr: none). Plain pointers: read by the handler.
thread_local const PluginSite* t_site = nullptr;
thread_local const char* t_entry = nullptr;

std::atomic<const char*> g_advice{"fix the plugin and run again"};
std::array<struct sigaction, kGuardedSignals.size()> g_previous{};  // written once, before use

const char* signal_name(int sig) {
  switch (sig) {
    case SIGSEGV: return "SIGSEGV";
    case SIGBUS: return "SIGBUS";
    case SIGFPE: return "SIGFPE";
    case SIGILL: return "SIGILL";
    case SIGABRT: return "SIGABRT";
  }
  return "a signal";
}

// The crash line in pieces, so that the handler writes it without allocating.
constexpr std::size_t kLinePieces = 11;
std::array<const char*, kLinePieces> line_pieces(const PluginSite& site, const char* entry,
                                                 const char* sig, const char* advice) {
  return {"mslsim: the plugin of team '",
          site.team.c_str(),
          "' (",
          site.path.c_str(),
          ") crashed (",
          sig,
          ") in ",
          entry,
          "; ",
          advice,
          "\n"};
}

std::size_t length(const char* s) {  // strlen is not on every list of async-signal-safe calls
  std::size_t n = 0;
  while (s[n] != '\0') ++n;
  return n;
}

void write_all(const char* s) {
  std::size_t left = length(s);
  while (left > 0) {
    const ssize_t n = ::write(STDERR_FILENO, s, left);
    if (n <= 0) return;
    s += n;
    left -= static_cast<std::size_t>(n);
  }
}

extern "C" void on_plugin_fault(int sig, siginfo_t* info, void*) {
  if (const PluginSite* site = t_site) {
    for (const char* piece : line_pieces(*site, t_entry, signal_name(sig), g_advice.load()))
      write_all(piece);
    ::_exit(kPluginCrashExitCode);
  }
  // Not in a plugin call: the action there was before, and the signal again (a fault repeats
  // by itself when the faulting instruction runs again; a sent signal is raised once more).
  for (std::size_t i = 0; i < kGuardedSignals.size(); ++i)
    if (kGuardedSignals[i] == sig) sigaction(sig, &g_previous[i], nullptr);
  if (info == nullptr || info->si_code <= 0) raise(sig);
}

void install_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    struct sigaction sa {};
    sa.sa_sigaction = on_plugin_fault;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_SIGINFO | SA_ONSTACK;
    for (std::size_t i = 0; i < kGuardedSignals.size(); ++i)
      sigaction(kGuardedSignals[i], &sa, &g_previous[i]);
  });
}

// The thread's alternate signal stack, made at its first plugin call unless it has one (a
// sanitizer's), and taken down before it is freed when the thread ends.
class AltStack {
 public:
  AltStack() {
    stack_t current{};
    if (sigaltstack(nullptr, &current) == 0 && (current.ss_flags & SS_DISABLE) == 0) return;
    const std::size_t size = std::max<std::size_t>(SIGSTKSZ, 64 * 1024);
    memory_ = std::make_unique<char[]>(size);
    stack_t s{};
    s.ss_sp = memory_.get();
    s.ss_size = size;
    if (sigaltstack(&s, nullptr) != 0) memory_.reset();
  }
  ~AltStack() {
    if (!memory_) return;
    stack_t off{};
    off.ss_flags = SS_DISABLE;
    sigaltstack(&off, nullptr);
  }
  AltStack(const AltStack&) = delete;
  AltStack& operator=(const AltStack&) = delete;

 private:
  std::unique_ptr<char[]> memory_;
};

}  // namespace

PluginCallGuard::PluginCallGuard(const PluginSite& site, const char* entry)
    : outer_site_(t_site), outer_entry_(t_entry) {
  install_handlers();
  thread_local AltStack alt_stack;
  t_entry = entry;
  t_site = &site;
}

PluginCallGuard::~PluginCallGuard() {
  t_site = outer_site_;
  t_entry = outer_entry_;
}

void set_plugin_crash_advice(const std::string& advice) {
  // Each kept for the life of the process: the handler may read the old one at any moment.
  static std::mutex mutex;
  static std::vector<std::unique_ptr<const std::string>> kept;
  const std::lock_guard lock(mutex);
  kept.push_back(std::make_unique<const std::string>(advice));
  g_advice.store(kept.back()->c_str());
}

std::string plugin_crash_line(const PluginSite& site, const char* entry, const char* sig) {
  std::string line;
  for (const char* piece : line_pieces(site, entry, sig, g_advice.load())) line += piece;
  return line;
}

}  // namespace mslsim
