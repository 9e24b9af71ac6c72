// Placeholder until the engine benchmark lands: reports that it is missing.
#include "tools/bench.h"

namespace mslsim::tools {

nlohmann::json bench_engine(const BenchOptions&) { return {{"available", false}}; }

}  // namespace mslsim::tools
