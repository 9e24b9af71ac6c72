// Placeholder until the matches benchmark lands: reports that it is missing.
#include "tools/bench.h"

namespace mslsim::tools {

nlohmann::json bench_matches(const BenchOptions&) { return {{"available", false}}; }

}  // namespace mslsim::tools
