#include "tools/size_text.h"

#include <cstdio>

namespace mslsim::tools {

std::string size_text(std::uintmax_t bytes) {
  constexpr std::uintmax_t kKilo = 1024, kMega = 1024 * 1024;
  if (bytes < kKilo) return std::to_string(bytes) + " bytes";
  if (bytes < kMega) return std::to_string((bytes + kKilo / 2) / kKilo) + " KB";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f MB",
                static_cast<double>(bytes) / static_cast<double>(kMega));
  return buf;
}

}  // namespace mslsim::tools
