// Runs the mslsim binary as a user would and captures its exit code and output.
#pragma once

#include <cstdlib>

#include <gtest/gtest.h>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace mslsim::testing {

struct CliResult {
  int exit_code = -1;
  std::string out;  // standard output
  std::string err;  // standard error
};

inline std::string tmp_path(const std::string& name) {
  return std::string(MSLSIM_TEST_TMPDIR) + "/" + name;
}

inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// `args` is appended to the binary's path verbatim (shell syntax). Output files are named after
// the running test, so tests that ctest runs in parallel never share them.
inline CliResult run_mslsim(const std::string& args) {
  static int counter = 0;
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string tag = std::string(info ? info->test_suite_name() : "cli") + "." +
                          (info ? info->name() : "run") + "." + std::to_string(counter++);
  const std::string out = tmp_path(tag + ".out"), err = tmp_path(tag + ".err");
  const std::string cmd =
      std::string(MSLSIM_BINARY) + " " + args + " >" + out + " 2>" + err + " </dev/null";
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

}  // namespace mslsim::testing
