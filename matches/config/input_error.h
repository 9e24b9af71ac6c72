// The one error that means "bad usage, configuration or input" (docs/design.md §5): the command
// exits with code 2 and prints what(), which names the file, flag, key or line.
#pragma once

#include <stdexcept>

namespace mslsim {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace mslsim
