// A Python callable as the corner batch's selector of one's own (docs/design.md §5d): called from
// the batch's threads, each call under the GIL; what it raises (or an answer other than "push" or
// "pass", a ValueError) ends the batch as an OwnCodeError that carries the Python exception.
#pragma once

#include <pybind11/pybind11.h>

#include "matches/corners/corner_request.h"

namespace mslsim::python {

CornerSelector python_selector(pybind11::object callable);

}  // namespace mslsim::python
