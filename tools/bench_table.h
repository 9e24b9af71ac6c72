// `mslsim bench`'s terminal table: a block per part, one figure a line (its name, its value),
// nested figures named by their dotted path. The JSON result is written only with --json.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace mslsim::tools {

std::string bench_table(const std::string& part, const nlohmann::json& figures);

}  // namespace mslsim::tools
