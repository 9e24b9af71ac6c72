// Where a command's output goes (docs/robustness.md): a result (--json), a page (-o), standings.
//   "-"                    standard output, flushed and checked;
//   a new name or a regular file: written whole beside it (NAME.partial) and renamed over it, so
//                          the name never holds half a file and a failed write keeps the old one;
//   anything else that exists (a device such as /dev/null or /dev/full, a named pipe, a symbolic
//                          link such as /dev/stdout): written in place, never replaced.
// Every write is checked: a failure is an InputError (exit 2) naming the option, the target and
// the system's reason, and no .partial file is left behind.
#pragma once

#include <string>
#include <string_view>

namespace mslsim::tools {

// Writes `text` to `target` as `option` ("--json", "-o") names it; gzip-compressed when `gzip`.
void write_output_file(const std::string& target, std::string_view text, const std::string& option,
                       bool gzip = false);

// Flushes standard output and says whether everything written to it arrived; a failed write to
// a full device is otherwise lost silently. The message ("WHAT: standard output: write failed
// (REASON)", WHAT left out when empty) names the system's reason when there is one.
void check_standard_output(const std::string& what);

}  // namespace mslsim::tools
