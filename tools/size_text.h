// A file's size as the terminal prints it: "812 bytes", "63 KB" below a megabyte (where MB would
// read 0), "1.4 MB" from there (1 KB = 1024 bytes).
#pragma once

#include <cstdint>
#include <string>

namespace mslsim::tools {

std::string size_text(std::uintmax_t bytes);

}  // namespace mslsim::tools
