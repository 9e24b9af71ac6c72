#include "python/selector.h"

#include <memory>
#include <string>

#include "matches/own_code_error.h"
#include "python/json_py.h"

namespace mslsim::python {

namespace py = pybind11;

CornerSelector python_selector(py::object callable) {
  if (!PyCallable_Check(callable.ptr()))
    throw py::type_error("selector: expected a callable taking the decision (a dict), got " +
                         py::repr(callable).cast<std::string>());
  // Copies of the request share one reference; the last one lets go of it under the GIL.
  std::shared_ptr<py::object> held(new py::object(std::move(callable)), [](py::object* o) {
    py::gil_scoped_acquire gil;
    delete o;
  });
  return [held](const nlohmann::json& decision) -> agents::Skill {
    py::gil_scoped_acquire gil;
    try {
      const py::object answer = (*held)(to_python(decision));
      if (py::isinstance<py::str>(answer)) {
        const auto text = answer.cast<std::string>();
        if (text == "push") return agents::Skill::Push;
        if (text == "pass") return agents::Skill::Pass;
      }
      throw py::value_error("selector returned " + py::repr(answer).cast<std::string>() +
                            ": expected \"push\" or \"pass\"");
    } catch (const std::exception& e) {
      throw OwnCodeError(std::string("selector: ") + e.what(), std::current_exception());
    }
  };
}

}  // namespace mslsim::python
