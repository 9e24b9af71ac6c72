// libFuzzer: a team file (--home F) resolved over the defaults.
#include "matches/config/team_file.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = mslsim::fuzz::as_file(data, size, ".team.json");
  return mslsim::fuzz::accepted_or_refused(
      [&] { mslsim::load_team(path, mslsim::Config::defaults()); });
}
