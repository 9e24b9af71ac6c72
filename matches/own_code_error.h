// A failure of the user's own code in the loop (docs/design.md §5d: a Python selector, a plugin):
// it ends the whole batch, never counted as one failed episode, and carries its cause so that the
// caller (the Python module) rethrows the very exception, its type and message kept.
#pragma once

#include <exception>
#include <stdexcept>
#include <string>

namespace mslsim {

class OwnCodeError : public std::runtime_error {
 public:
  OwnCodeError(const std::string& what, std::exception_ptr cause)
      : std::runtime_error(what), cause_(std::move(cause)) {}
  const std::exception_ptr& cause() const { return cause_; }

 private:
  std::exception_ptr cause_;
};

}  // namespace mslsim
