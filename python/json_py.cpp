#include "python/json_py.h"

#include <string>

namespace mslsim::python {

namespace py = pybind11;
using nlohmann::json;

py::object to_python(const json& v) {
  switch (v.type()) {
    case json::value_t::null: return py::none();
    case json::value_t::boolean: return py::bool_(v.get<bool>());
    case json::value_t::number_integer: return py::int_(v.get<std::int64_t>());
    case json::value_t::number_unsigned: return py::int_(v.get<std::uint64_t>());
    case json::value_t::number_float: return py::float_(v.get<double>());
    case json::value_t::string: return py::str(v.get_ref<const std::string&>());
    case json::value_t::array: {
      py::list out(v.size());
      for (std::size_t i = 0; i < v.size(); ++i) out[i] = to_python(v[i]);
      return out;
    }
    case json::value_t::object: {
      py::dict out;
      for (const auto& [key, value] : v.items()) out[py::str(key)] = to_python(value);
      return out;
    }
    default: return py::none();  // binary and discarded values: never in a result
  }
}

json from_python(const py::handle& v) {
  if (v.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>();
  if (py::isinstance<py::int_>(v)) return v.cast<std::int64_t>();
  if (py::isinstance<py::float_>(v)) return v.cast<double>();
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  if (py::isinstance<py::dict>(v)) {
    json out = json::object();
    for (const auto& [key, value] : v.cast<py::dict>())
      out[py::str(key).cast<std::string>()] = from_python(value);
    return out;
  }
  if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
    json out = json::array();
    for (const auto& item : v) out.push_back(from_python(item));
    return out;
  }
  throw py::type_error("cannot be given as JSON: " + py::repr(v).cast<std::string>());
}

}  // namespace mslsim::python
