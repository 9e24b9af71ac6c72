#include "python/log_frames.h"

#include <utility>
#include <vector>

#include <pybind11/numpy.h>

#include "python/json_py.h"

namespace mslsim::python {

namespace py = pybind11;

namespace {

// The vector moved to the heap and shown as a 1-d array that owns it.
template <class T>
py::array numpy(std::vector<T>&& v, const py::dtype& dtype = py::dtype::of<T>()) {
  auto* owner = new std::vector<T>(std::move(v));
  const py::capsule base(owner, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  return py::array(dtype, {static_cast<py::ssize_t>(owner->size())},
                   {static_cast<py::ssize_t>(sizeof(T))}, owner->data(), base);
}

py::tuple category(CategoryColumn&& c) {
  py::list names;
  for (const auto& n : c.names) names.append(py::str(n));
  return py::make_tuple(numpy(std::move(c.codes)), names);
}

}  // namespace

py::dict log_columns(LogTables&& t) {
  py::dict out;
  out["header"] = to_python(t.header);
  out["summary"] = to_python(t.summary);
  RobotTable& r = t.robots;
  py::dict robots;
  robots["t_ms"] = numpy(std::move(r.t_ms));
  robots["team"] = category(std::move(r.team));
  robots["id"] = numpy(std::move(r.id));
  robots["x"] = numpy(std::move(r.x));
  robots["y"] = numpy(std::move(r.y));
  robots["theta"] = numpy(std::move(r.theta));
  robots["vx"] = numpy(std::move(r.vx));
  robots["vy"] = numpy(std::move(r.vy));
  robots["omega"] = numpy(std::move(r.omega));
  robots["has_ball"] = numpy(std::move(r.has_ball), py::dtype("bool"));
  robots["role"] = category(std::move(r.role));
  robots["action"] = category(std::move(r.action));
  out["robots"] = robots;
  BallTable& b = t.ball;
  py::dict ball;
  ball["t_ms"] = numpy(std::move(b.t_ms));
  ball["x"] = numpy(std::move(b.x));
  ball["y"] = numpy(std::move(b.y));
  ball["z"] = numpy(std::move(b.z));
  ball["vx"] = numpy(std::move(b.vx));
  ball["vy"] = numpy(std::move(b.vy));
  ball["vz"] = numpy(std::move(b.vz));
  ball["play_mode"] = category(std::move(b.play_mode));
  out["ball"] = ball;
  EventTable& e = t.events;
  py::dict events;
  events["t_ms"] = numpy(std::move(e.t_ms));
  events["kind"] = category(std::move(e.kind));
  events["team"] = category(std::move(e.team));
  events["id"] = numpy(std::move(e.id));
  for (std::size_t c = 0; c < e.field_names.size(); ++c) {
    if (events.contains(e.field_names[c])) continue;  // a field named like a fixed column
    py::list column(e.fields[c].size());
    for (std::size_t i = 0; i < e.fields[c].size(); ++i) column[i] = to_python(e.fields[c][i]);
    events[py::str(e.field_names[c])] = column;
  }
  out["events"] = events;
  return out;
}

}  // namespace mslsim::python
