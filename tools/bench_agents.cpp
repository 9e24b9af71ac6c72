// Placeholder until the agents benchmark lands: reports that it is missing.
#include "tools/bench.h"

namespace mslsim::tools {

nlohmann::json bench_agents(const BenchOptions&) { return {{"available", false}}; }

}  // namespace mslsim::tools
