// JSON values as Python objects and back (null None, booleans, integers, floats, strings, lists,
// dicts): the commands' results become dicts equal to the JSON the command line writes.
#pragma once

#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

namespace mslsim::python {

pybind11::object to_python(const nlohmann::json& value);
// A Python value of those kinds as JSON; TypeError for anything else.
nlohmann::json from_python(const pybind11::handle& value);

}  // namespace mslsim::python
