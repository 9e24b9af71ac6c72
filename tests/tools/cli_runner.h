// Runs the mslsim binary as a user would and captures its exit code and output.
#pragma once

#include <cstdlib>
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

inline std::string tmp_path(const std::string& name) { return std::string(MSLSIM_TEST_TMPDIR) + "/" + name; }

inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// `args` is appended to the binary's path verbatim (shell syntax).
inline CliResult run_mslsim(const std::string& args, const std::string& tag = "cli") {
  const std::string out = tmp_path(tag + ".out"), err = tmp_path(tag + ".err");
  const std::string cmd = std::string(MSLSIM_BINARY) + " " + args + " >" + out + " 2>" + err + " </dev/null";
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

}  // namespace mslsim::testing
