// libFuzzer: a result file as merge, analyze and learn read it (read_corners_result: the guarded
// reader and the corners schema), then merged as one shard and analysed by a feature.
#include "matches/corners/corner_analysis.h"
#include "matches/corners/corner_results.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = mslsim::fuzz::as_file(data, size, ".result.json");
  return mslsim::fuzz::accepted_or_refused([&] {
    const nlohmann::json result = mslsim::read_corners_result(path);
    mslsim::merge_corner_results({result});
    mslsim::corner_analysis(result, {"receiver_line_dist"}, 3);
  });
}
