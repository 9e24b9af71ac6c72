// Text in the SVG pictures (render's field, its legend): numbers to a hundredth and text escaped
// for XML.
#pragma once

#include <cstdio>
#include <string>

namespace mslsim::tools {

// A coordinate or size to two decimals ("%.2f"): a hundredth of a pixel is below what shows.
inline std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

// `s` with the characters XML gives a meaning to (< > & ") as entities.
inline std::string escape(const std::string& s) {
  std::string out;
  for (char c : s)
    out += c == '<'   ? "&lt;"
           : c == '>' ? "&gt;"
           : c == '&' ? "&amp;"
           : c == '"' ? "&quot;"
                      : std::string(1, c);
  return out;
}

}  // namespace mslsim::tools
