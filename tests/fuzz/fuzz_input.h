// What every libFuzzer target of tests/fuzz shares: the input as a file (the readers take paths,
// as the command line gives them), and the contract checked: a reader either accepts the input
// or refuses it with an InputError (exit 2 in the command line). Any other exception escapes
// and libFuzzer reports it; a crash, a leak or an out-of-bounds access is reported by the
// sanitizers (docs/robustness.md "Fuzzing").
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include "matches/config/config.h"

namespace mslsim::fuzz {

// The input written to this process's own file; its path.
inline std::string as_file(const std::uint8_t* data, std::size_t size, const char* suffix) {
  const std::string path = "/tmp/mslsim_fuzz_" + std::to_string(::getpid()) + suffix;
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

template <class Read>
int accepted_or_refused(Read&& read) {
  try {
    read();
  } catch (const InputError&) {  // refused as input: exit 2, the contract
  }
  return 0;
}

}  // namespace mslsim::fuzz
