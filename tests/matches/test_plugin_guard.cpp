// The guard around plugin calls (matches/plugin/plugin_guard.h, docs/plugins.md "A plugin that
// crashes"): a fault inside a guarded call, on the main thread or another one, by a bad write,
// an abort or a stack overflow, ends the process with exit code 2 and the line naming the team,
// the library, the signal and the entry point; a fault outside any guarded call keeps its
// earlier action (killed by the signal, or the address sanitizer's report), before and after
// guarded calls.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <csignal>
#include <cstdlib>
#include <thread>

#include "matches/plugin/plugin_guard.h"

using namespace mslsim;

namespace {

const PluginSite kSite{"crasher", "/plugins/libcrash.so"};

volatile int* volatile g_nowhere = nullptr;

// A bad write, as a faulty plugin makes it; the undefined-behaviour sanitizer would report and end
// the process first (exit 1), so it is told to let the write reach the hardware's fault.
__attribute__((no_sanitize("undefined"))) void write_through_null() { *g_nowhere = 1; }

// Deep enough to run off any thread's stack; the volatile keeps it from becoming a loop.
int recurse(int depth) {
  if (depth < 0) return 0;  // never: an end the compiler cannot rule out
  volatile char frame[4096];
  frame[0] = static_cast<char>(depth);
  return recurse(depth + 1) + frame[0];
}

}  // namespace

TEST(PluginGuardDeathTest, TheLineNamesTheTeamTheLibraryTheSignalAndTheEntryPoint) {
  EXPECT_EQ(plugin_crash_line(kSite, "tick", "SIGSEGV"),
            "mslsim: the plugin of team 'crasher' (/plugins/libcrash.so) crashed (SIGSEGV) in "
            "tick; fix the plugin and run again\n");
}

TEST(PluginGuardDeathTest, AFaultInsideAGuardedCallExitsTwoWithTheLine) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        const PluginCallGuard guard(kSite, "tick");
        write_through_null();
      },
      ::testing::ExitedWithCode(kPluginCrashExitCode),
      "the plugin of team 'crasher' \\(/plugins/libcrash.so\\) crashed \\(SIGSEGV\\) in tick");
  EXPECT_EXIT(
      {
        const PluginCallGuard guard(kSite, "choose_corner");
        std::abort();
      },
      ::testing::ExitedWithCode(kPluginCrashExitCode), "crashed \\(SIGABRT\\) in choose_corner");
}

TEST(PluginGuardDeathTest, AStackOverflowOnAnotherThreadIsCaughtOnItsAlternateStack) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        std::thread worker([] {
          const PluginCallGuard guard(kSite, "on_refbox");
          std::exit(recurse(0));
        });
        worker.join();
      },
      ::testing::ExitedWithCode(kPluginCrashExitCode), "crashed \\(SIGSEGV\\) in on_refbox");
}

// Built with the address sanitizer (GCC's macro, clang's feature test).
#if defined(__SANITIZE_ADDRESS__)
#define MSLSIM_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define MSLSIM_TEST_ASAN 1
#endif
#endif

// How a process dies of `signal` with the action it had before any guard: the signal's default
// (killed by it), or under the address sanitizer that runtime's own report (it installs handlers
// for SIGSEGV, SIGBUS and SIGFPE first, and ends the process itself). Not the guard's exit code.
bool died_as_without_a_guard(int status, int signal) {
#ifdef MSLSIM_TEST_ASAN
  (void)signal;
  return !(WIFEXITED(status) && WEXITSTATUS(status) == kPluginCrashExitCode);
#else
  return WIFSIGNALED(status) && WTERMSIG(status) == signal;
#endif
}

#ifdef MSLSIM_TEST_ASAN
constexpr const char* kUnguardedReport = "AddressSanitizer";
#else
constexpr const char* kUnguardedReport = "";
#endif

TEST(PluginGuardDeathTest, AFaultOutsideGuardedCallsKeepsItsDefaultAction) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        { const PluginCallGuard guard(kSite, "tick"); }  // the handlers are installed now
        write_through_null();
      },
      [](int status) { return died_as_without_a_guard(status, SIGSEGV); }, kUnguardedReport);
  EXPECT_EXIT(
      {
        { const PluginCallGuard guard(kSite, "tick"); }
        std::raise(SIGFPE);
      },
      [](int status) { return died_as_without_a_guard(status, SIGFPE); }, kUnguardedReport);
}

TEST(PluginGuardDeathTest, NestedGuardsNameTheInnermostCallAndRestoreTheOuter) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  const PluginSite other{"second", "/plugins/libsecond.so"};
  EXPECT_EXIT(
      {
        const PluginCallGuard outer(kSite, "tick");
        { const PluginCallGuard inner(other, "destroy"); }
        write_through_null();
      },
      ::testing::ExitedWithCode(kPluginCrashExitCode),
      "team 'crasher' \\(/plugins/libcrash.so\\) crashed \\(SIGSEGV\\) in tick");
}
