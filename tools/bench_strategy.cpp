// Placeholder until the strategy benchmark lands: reports that it is missing.
#include "tools/bench.h"

namespace mslsim::tools {

nlohmann::json bench_strategy(const BenchOptions&) { return {{"available", false}}; }

}  // namespace mslsim::tools
