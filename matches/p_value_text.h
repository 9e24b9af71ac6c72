// How every table and page prints a p-value (the terminal here; tools/web/common.js
// mslsim.pValue the same): "< 0.0001" below 0.0001, else four decimals ("0.0213", "1.0000"),
// so that a tiny p never reads "0.0000".
#pragma once

#include <string>

namespace mslsim {

inline constexpr double kPValueFloor = 1e-4;  // below this a p-value prints as "< 0.0001"

std::string p_value_text(double p);
// "= 0.0213" or "< 0.0001": what follows "p" in a sentence.
std::string p_value_phrase(double p);

}  // namespace mslsim
