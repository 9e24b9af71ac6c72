// The guard around every call into a plugin team's code (docs/plugins.md "A plugin that
// crashes"): a plugin that faults (SIGSEGV, SIGBUS, SIGFPE, SIGILL) or aborts (SIGABRT) while
// mslsim is inside one of its functions ends the run with exit code 2 and one line on stderr
// naming the team, its library and the entry point, instead of killing mslsim by the signal.
//
// The handlers are installed once, when the first guard is made, with an alternate signal stack
// for each thread that calls a plugin (a plugin that overflows its stack still gets its line).
// A fault outside a plugin call finds no call on its thread: the handler puts back the action
// that was there before (the default, or a sanitizer's) and the fault takes its usual course.
// Only faults are caught: a plugin that hangs, or corrupts memory without faulting, is not.
#pragma once

#include <string>

namespace mslsim {

inline constexpr int kPluginCrashExitCode = 2;

// What the crash line says of one plugin team, built before any call (the handler only writes).
struct PluginSite {
  std::string team;  // the team's name
  std::string path;  // the plugin's library
};

// While alive, the calling thread is inside `entry` of the plugin at `site` (both outlive it).
class PluginCallGuard {
 public:
  PluginCallGuard(const PluginSite& site, const char* entry);
  ~PluginCallGuard();
  PluginCallGuard(const PluginCallGuard&) = delete;
  PluginCallGuard& operator=(const PluginCallGuard&) = delete;

 private:
  const PluginSite* outer_site_;
  const char* outer_entry_;
};

// What the crash line advises after its "; " (default: "fix the plugin and run again"); a batch
// with a ledger says that its finished pieces are kept and how to resume. Set it before plugin
// calls begin (it is read by the handler without a lock).
void set_plugin_crash_advice(const std::string& advice);

// The line the handler writes for a crash in `entry` by `signal_name` (SIGSEGV, ...), newline
// included: what tests and docs quote.
std::string plugin_crash_line(const PluginSite& site, const char* entry, const char* signal_name);

}  // namespace mslsim
