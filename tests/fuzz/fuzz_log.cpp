// libFuzzer: a match log (header and lines, plain or gzip) read as replay and render read it.
#include "matches/match/match_log.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = mslsim::fuzz::as_file(data, size, ".jsonl");
  return mslsim::fuzz::accepted_or_refused([&] {
    mslsim::MatchLogReader log(path);
    nlohmann::json record;
    while (log.next(record)) {
    }
  });
}
