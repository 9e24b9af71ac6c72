#include "matches/p_value_text.h"

#include <cmath>
#include <cstdio>

namespace mslsim {

std::string p_value_text(double p) {
  if (!std::isfinite(p)) return "-";
  if (p < kPValueFloor) return "< 0.0001";
  char buf[16];
  std::snprintf(buf, sizeof buf, "%.4f", p);
  return buf;
}

std::string p_value_phrase(double p) {
  const std::string text = p_value_text(p);
  return text.starts_with("<") ? text : "= " + text;
}

}  // namespace mslsim
