// libFuzzer: a result file as merge reads it (the guarded reader, then the merge of one shard).
#include "matches/config/guarded_json.h"
#include "matches/corners/corner_results.h"
#include "matches/match/log_file.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = mslsim::fuzz::as_file(data, size, ".result.json");
  return mslsim::fuzz::accepted_or_refused([&] {
    const auto text = mslsim::read_whole_file(path);
    mslsim::read_guarded_json(text.value_or(""), "result file '" + path + "'");
  });
}
