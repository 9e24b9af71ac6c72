// libFuzzer: a configuration file (--config) read over the embedded defaults.
#include "matches/config/config.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = mslsim::fuzz::as_file(data, size, ".json");
  return mslsim::fuzz::accepted_or_refused([&] { mslsim::Config::defaults().merge_file(path); });
}
