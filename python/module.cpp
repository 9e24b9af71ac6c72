// The Python module's extension _mslsim (docs/design.md §5d, docs/python.md): the commands corners,
// match, sweep and tournament through the same requests as the command line
// (tools/command_requests.h), their JSON results as dicts; the log reader's columns. Simulations
// run with the GIL released; a selector of one's own takes it for each call.
#include <cmath>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "matches/config/config.h"
#include "matches/corners/corner_batch.h"
#include "matches/corners/sweep.h"
#include "matches/match/log_tables.h"
#include "matches/match/match_runner.h"
#include "matches/own_code_error.h"
#include "matches/tournament/tournament.h"
#include "matches/version.h"
#include "python/json_py.h"
#include "python/log_frames.h"
#include "python/motion_world.h"
#include "python/selector.h"
#include "tools/command_requests.h"

namespace py = pybind11;
using nlohmann::json;

namespace mslsim::python {

namespace {

// None, "a,b" or a list of strings (a command line's comma list or repeated option).
std::vector<std::string> strings_of(const py::object& v, const char* name, bool split) {
  std::vector<std::string> out;
  if (v.is_none()) return out;
  if (py::isinstance<py::str>(v)) {
    const auto text = v.cast<std::string>();
    if (!split) return {text};
    std::stringstream in(text);
    for (std::string part; std::getline(in, part, ',');) out.push_back(part);
    return out;
  }
  if (!py::isinstance<py::list>(v) && !py::isinstance<py::tuple>(v))
    throw py::type_error(std::string(name) + ": expected a string or a list of strings, got " +
                         py::repr(v).cast<std::string>());
  for (const auto& item : v) {
    if (!py::isinstance<py::str>(item))
      throw py::type_error(std::string(name) + ": expected strings, got " +
                           py::repr(item).cast<std::string>());
    out.push_back(item.cast<std::string>());
  }
  return out;
}

// --set's KEY=VALUE strings: a string, a list of them, or a dict {key: value}.
std::vector<std::string> sets_of(const py::object& v) {
  if (!py::isinstance<py::dict>(v)) return strings_of(v, "set", false);
  std::vector<std::string> out;
  for (const auto& [key, value] : v.cast<py::dict>()) {
    const json j = from_python(value);
    out.push_back(py::str(key).cast<std::string>() + "=" +
                  (j.is_string() ? j.get<std::string>() : j.dump()));
  }
  return out;
}

tools::CommonOptions common(std::uint64_t seed, int threads, const py::object& set,
                            const py::object& config) {
  tools::CommonOptions o;
  o.seed = seed;
  o.threads = threads;
  o.sets = sets_of(set);
  o.config_files = strings_of(config, "config", false);
  return o;
}

std::string team_or(const py::object& v, const char* name) {
  if (v.is_none()) return std::string(kDefaultTeam);
  if (!py::isinstance<py::str>(v))
    throw py::type_error(std::string(name) + ": expected a preset name or a team file");
  return v.cast<std::string>();
}

// Runs `body` without the GIL; a failure of the user's own code comes back as what it raised.
py::object released(const std::function<json()>& body) {
  json result;
  std::exception_ptr own;
  {
    py::gil_scoped_release release;
    try {
      result = body();
    } catch (const OwnCodeError& e) {
      own = e.cause();
    }
  }
  if (own) std::rethrow_exception(own);
  return to_python(result);
}

py::object corners(int episodes, std::uint64_t seed, int threads, const py::object& home,
                   const py::object& away, const py::object& set, const py::object& strategy,
                   int draws, const py::object& selector, const py::object& config,
                   const py::object& decide, bool trace) {
  tools::CornersArgs a;
  a.common = common(seed, threads, set, config);
  a.episodes = episodes;
  a.home = team_or(home, "home");
  a.away = team_or(away, "away");
  a.strategies = strings_of(strategy, "strategy", true);
  if (!decide.is_none()) a.decide = decide.cast<std::string>();
  a.trace = trace;
  a.quiet = true;
  a.draws = draws;
  CornerRequest request = tools::corners_request(a);
  if (!selector.is_none()) request.selector = python_selector(selector);
  return released([&] { return run_corners(request, nullptr); });
}

py::object sweep(const py::object& param, int episodes, std::uint64_t seed, int threads,
                 const py::object& home, const py::object& away, const py::object& set,
                 const py::object& strategy, const py::object& selector, const py::object& config) {
  tools::SweepArgs a;
  a.common = common(seed, threads, set, config);
  a.params = strings_of(param, "param", false);
  a.episodes = episodes;
  a.home = team_or(home, "home");
  a.away = team_or(away, "away");
  a.strategies = strings_of(strategy, "strategy", true);
  a.quiet = true;
  auto request = tools::sweep_request(a);
  if (!selector.is_none()) request.first.selector = python_selector(selector);
  return released([&] { return run_sweep(request.first, request.second, nullptr); });
}

py::object match(std::uint64_t seed, const py::object& home, const py::object& away,
                 double half_duration, const py::object& set, const py::object& config,
                 const py::object& log) {
  tools::MatchArgs a;
  a.common = common(seed, 1, set, config);
  a.home = team_or(home, "home");
  a.away = team_or(away, "away");
  a.half_duration = half_duration;
  if (!log.is_none()) a.log = py::str(log).cast<std::string>();
  a.quiet = true;
  const MatchRequest request = tools::match_request(a);
  return released([&] { return play_match(request); });
}

py::object tournament(const py::object& teams, int games, std::uint64_t seed, int threads,
                      double half_duration, const py::object& vary, const py::object& set,
                      const py::object& config, const py::object& log_dir) {
  tools::TournamentArgs a;
  a.common = common(seed, threads, set, config);
  a.teams = strings_of(teams, "teams", true);
  a.games = games;
  a.half_duration = half_duration;
  a.vary = strings_of(vary, "vary", false);
  if (!log_dir.is_none()) a.log_dir = py::str(log_dir).cast<std::string>();
  a.quiet = true;
  const TournamentRequest request = tools::tournament_request(a);
  return released([&] { return run_tournament(request, nullptr); });
}

py::dict read_log_columns(const py::object& path) {
  const auto file = py::str(path).cast<std::string>();
  LogTables tables;
  {
    py::gil_scoped_release release;
    tables = read_log_tables(file);
  }
  return log_columns(std::move(tables));
}

}  // namespace

}  // namespace mslsim::python

PYBIND11_MODULE(_mslsim, m) {
  using namespace mslsim::python;
  namespace mp = mslsim::python;
  m.doc() = "mslsim's commands and log reader (see the package mslsim and docs/python.md)";
  // Bad input is a ValueError carrying the command line's message.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const mslsim::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  m.def("version", [] { return std::string(mslsim::mslsim_version()); });
  m.def("corners", &mp::corners, py::arg("episodes"), py::arg("seed") = 1, py::arg("threads") = 0,
        py::arg("home") = py::none(), py::arg("away") = py::none(), py::arg("set") = py::none(),
        py::arg("strategy") = py::none(), py::arg("draws") = 1, py::arg("selector") = py::none(),
        py::arg("config") = py::none(), py::arg("decide") = py::none(), py::arg("trace") = false,
        "the corner benchmark (mslsim corners): the mslsim.corners/1 result as a dict");
  m.def("sweep", &mp::sweep, py::arg("param"), py::arg("episodes") = 100, py::arg("seed") = 1,
        py::arg("threads") = 0, py::arg("home") = py::none(), py::arg("away") = py::none(),
        py::arg("set") = py::none(), py::arg("strategy") = py::none(),
        py::arg("selector") = py::none(), py::arg("config") = py::none(),
        "a grid over configuration keys (mslsim sweep): the mslsim.sweep/1 result as a dict");
  m.def("match", &mp::match, py::arg("seed") = 1, py::arg("home") = py::none(),
        py::arg("away") = py::none(), py::arg("half_duration") = 0.0, py::arg("set") = py::none(),
        py::arg("config") = py::none(), py::arg("log") = py::none(),
        "one full match (mslsim match): the mslsim.match/1 result as a dict");
  m.def("tournament", &mp::tournament, py::arg("teams"), py::arg("games"), py::arg("seed") = 1,
        py::arg("threads") = 0, py::arg("half_duration") = 0.0, py::arg("vary") = py::none(),
        py::arg("set") = py::none(), py::arg("config") = py::none(),
        py::arg("log_dir") = py::none(),
        "a round robin (mslsim tournament): the mslsim.tournament/1 result as a dict");
  py::class_<mp::MotionWorld>(m, "MotionWorld",
                              "one robot alone on the field, driven in its own frame")
      .def(py::init([](std::uint64_t seed, const py::object& set, const py::object& config) {
             return mp::MotionWorld(mslsim::tools::resolve_config(mp::common(seed, 1, set, config)),
                                    seed);
           }),
           py::arg("seed") = 1, py::arg("set") = py::none(), py::arg("config") = py::none())
      .def("place", &mp::MotionWorld::place, py::arg("x"), py::arg("y"), py::arg("theta"))
      .def(
          "drive",
          [](mp::MotionWorld& w, double vx, double vy, double omega, int steps) {
            if (!std::isfinite(vx) || !std::isfinite(vy) || !std::isfinite(omega))
              throw py::value_error("drive: vx, vy and omega must be finite numbers");
            if (steps < 0) throw py::value_error("drive: steps must be >= 0");
            py::gil_scoped_release release;
            w.drive(vx, vy, omega, steps);
          },
          py::arg("vx"), py::arg("vy"), py::arg("omega"), py::arg("steps") = 1)
      .def("state", &mp::MotionWorld::state, "x, y, theta, vx, vy, omega (global frame)")
      .def_property_readonly("time", &mp::MotionWorld::time)
      .def_property_readonly("dt", &mp::MotionWorld::dt)
      .def_property_readonly("max_speed",
                             [](const mp::MotionWorld& w) { return w.robot().max_speed; })
      .def_property_readonly("max_omega",
                             [](const mp::MotionWorld& w) { return w.robot().max_omega; })
      .def_property_readonly("half_length",
                             [](const mp::MotionWorld& w) { return w.field().half_length(); })
      .def_property_readonly("half_width",
                             [](const mp::MotionWorld& w) { return w.field().half_width(); });
  m.def("read_log_columns", &mp::read_log_columns, py::arg("path"),
        "a log's columns as numpy arrays (mslsim.read_log makes the DataFrames)");
}
