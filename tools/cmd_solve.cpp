// `mslsim solve push` and `mslsim solve trajectory` (docs/design.md §5): the impact model inverted
// and the time-and-velocity planner: a table on standard output, the JSON result (schemas
// mslsim.solve.push/1 and mslsim.solve.trajectory/1) where --json F says ('-': standard output,
// the table then on standard error), as the other commands do.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include "strategy/strategy.h"
#include "tools/commands.h"

namespace mslsim::tools {
namespace {

namespace st = mslsim::strategy;

// docs/design.md §3 table, used only when the configuration has no such key yet.
constexpr double kDesignRobotMaxSpeed = 5.0;  // m/s, the thesis §1.1
constexpr double kDesignRobotMaxAccel = 2.5;  // m/s^2, NuBot / Carpe Noctem / Robotsports
constexpr double kDesignEn = 0.71;            // the thesis §3.3.2.3
constexpr double kDesignEt = 0.8;             // the thesis' tuned start value

double config_or(const Config& config, const char* key, double fallback) {
  return Config::find_key(key) ? config.number(key) : fallback;
}

st::Vec2 vec2(const std::string& text, const std::string& flag) {
  const auto v = parse_numbers(text, 2, flag);
  return {v[0], v[1]};
}

double number(const std::string& text, const std::string& flag) {
  return parse_numbers(text, 1, flag)[0];
}

nlohmann::json json_vec(const st::Vec2& v) { return nlohmann::json::array({v.x(), v.y()}); }

// As the other commands: the table on standard output (standard error with --json -), the JSON
// result only where --json says.
void emit(const CommonOptions& common, const std::string& table, const nlohmann::json& result) {
  print_summary(common, table);
  write_json_result(common, result);
}

std::string vec_text(const st::Vec2& v) {
  std::ostringstream o;
  o << "(" << v.x() << ", " << v.y() << ")";
  return o.str();
}

struct PushArgs {
  CommonOptions common;
  std::string v1, v2, vr, model = "thesis", method, step = "0.01", e_n, e_t;
};

void run_push(const PushArgs& a) {
  const Config config = resolve_config(a.common);
  const st::Vec2 v1 = vec2(a.v1, "--v1");
  const st::Vec2 v2 = vec2(a.v2, "--v2");
  st::ImpactCoefficients k{config_or(config, "agents.model.e_n", kDesignEn),
                           config_or(config, "agents.model.e_t", kDesignEt)};
  if (!a.e_n.empty()) k.e_n = number(a.e_n, "--e-n");
  if (!a.e_t.empty()) k.e_t = number(a.e_t, "--e-t");
  if (!(k.e_n > 0.0 && k.e_n <= 1.0))
    throw InputError("--e-n: expected a number in (0, 1], got " + std::to_string(k.e_n));
  if (!(k.e_t >= 0.0 && k.e_t <= 1.0))
    throw InputError("--e-t: expected a number in [0, 1], got " + std::to_string(k.e_t));
  st::ImpactModel model;
  if (a.model == "thesis") {
    model = st::ImpactModel::Thesis;
  } else if (a.model == "rigid") {
    model = st::ImpactModel::Rigid;
  } else {
    throw InputError("--model '" + a.model + "': expected thesis or rigid");
  }
  const std::string method = a.method.empty() ? (a.vr.empty() ? "analytic" : "search") : a.method;
  if (method != "analytic" && method != "search" && method != "brute")
    throw InputError("--method '" + method + "': expected analytic, search or brute");
  const double step = number(a.step, "--step");
  if (!(step > 0.0 && step <= 1.0))
    throw InputError("--step: expected a number in (0, 1] rad, got " + a.step);

  nlohmann::json out = {{"schema", "mslsim.solve.push/1"}, {"model", a.model}, {"method", method}};
  st::PushSolution sol;
  const bool direction_only = !a.vr.empty() || method != "analytic";
  if (!direction_only) {
    sol = st::solve_dynamic_push(v1, v2, model, k);
  } else {
    if (!(v2.norm() > 0.0)) throw InputError("--v2: the outgoing direction must be non-zero");
    st::PushAngleRequest rq;
    rq.v1 = v1;
    rq.v2 = v2;
    rq.vr = a.vr.empty() ? st::Vec2::Zero() : vec2(a.vr, "--vr");
    rq.model = model;
    rq.coeffs = k;
    rq.method = method == "brute" ? st::PushAngleMethod::Brute : st::PushAngleMethod::Search;
    rq.step = step;
    sol = st::solve_push_angle(rq);
    if (method == "brute") out["step"] = step;
  }
  out["feasible"] = sol.feasible;
  out["phi_s"] = sol.phi_s;
  out["vr"] = json_vec(sol.vr);
  out["v2"] = json_vec(sol.v2);
  if (direction_only) out["direction_error"] = sol.direction_error;
  out["ball_separates"] = sol.ball_separates;
  out["e_n"] = k.e_n;
  out["e_t"] = k.e_t;
  if (!sol.feasible) out["reason"] = sol.reason;
  std::ostringstream table;
  table << "solve push (" << a.model << " model, " << method << ", e_n " << k.e_n << ", e_t "
        << k.e_t << ")\n"
        << "  feasible        " << (sol.feasible ? "yes" : "no: " + sol.reason) << "\n"
        << "  phi_s           " << sol.phi_s << " rad\n"
        << "  vr              " << vec_text(sol.vr) << " m/s\n"
        << "  v2              " << vec_text(sol.v2) << " m/s\n";
  if (direction_only) table << "  direction error " << sol.direction_error << " rad\n";
  table << "  ball separates  " << (sol.ball_separates ? "yes" : "no") << "\n";
  emit(a.common, table.str(), out);
}

std::string sample_row(const nlohmann::json& s) {
  char row[128];
  std::snprintf(row, sizeof row, "%10.3f%10.3f%10.3f%10.3f%10.3f\n", s["t"].get<double>(),
                s["x"].get<double>(), s["y"].get<double>(), s["vx"].get<double>(),
                s["vy"].get<double>());
  return row;
}

struct TrajectoryArgs {
  CommonOptions common;
  std::string from, to, time, vmax, amax, sample = "0.01";
};

void run_trajectory(const TrajectoryArgs& a) {
  const Config config = resolve_config(a.common);
  const auto from = parse_numbers(a.from, 4, "--from");
  const auto to = parse_numbers(a.to, 4, "--to");
  st::TrajectoryRequest rq;
  rq.from.pos = {from[0], from[1]};
  rq.from.vel = {from[2], from[3]};
  rq.to.pos = {to[0], to[1]};
  rq.to.vel = {to[2], to[3]};
  rq.vmax = a.vmax.empty() ? config_or(config, "robot.max_speed", kDesignRobotMaxSpeed)
                           : number(a.vmax, "--vmax");
  rq.amax = a.amax.empty() ? config_or(config, "robot.max_accel", kDesignRobotMaxAccel)
                           : number(a.amax, "--amax");
  if (!(rq.vmax > 0.0)) throw InputError("--vmax: expected a speed > 0 m/s");
  if (!(rq.amax > 0.0)) throw InputError("--amax: expected an acceleration > 0 m/s^2");
  if (!a.time.empty()) {
    const double t = number(a.time, "--time");
    if (t < 0.0) throw InputError("--time: expected a time >= 0 s, got " + a.time);
    rq.time = t;
  }
  const double dt = number(a.sample, "--sample");
  if (!(dt > 0.0)) throw InputError("--sample: expected a sample interval > 0 s, got " + a.sample);
  const st::Trajectory tr = st::plan_trajectory(rq);
  if (tr.duration / dt > 1e7)
    throw InputError("--sample: " + a.sample + " s gives more than 10^7 samples");

  nlohmann::json samples = nlohmann::json::array();
  for (const auto& s : tr.samples(dt)) {
    samples.push_back({{"t", s.t},
                       {"x", s.state.pos.x()},
                       {"y", s.state.pos.y()},
                       {"vx", s.state.vel.x()},
                       {"vy", s.state.vel.y()}});
  }
  nlohmann::json out = {{"schema", "mslsim.solve.trajectory/1"},
                        {"feasible", tr.feasible},
                        {"reason", tr.reason},
                        {"duration", tr.duration},
                        {"vmax", rq.vmax},
                        {"amax", rq.amax},
                        {"samples", std::move(samples)}};
  std::ostringstream table;
  table << "solve trajectory (vmax " << rq.vmax << " m/s, amax " << rq.amax
        << " m/s^2): " << (tr.feasible ? "feasible" : "infeasible: " + tr.reason) << ", duration "
        << tr.duration << " s, " << out["samples"].size() << " samples (--json for all)\n"
        << "         t         x         y        vx        vy\n";
  // At most about ten rows, evenly spread, and the last.
  const auto& all = out["samples"];
  const std::size_t stride = std::max<std::size_t>(1, all.size() / 10);
  for (std::size_t i = 0; i < all.size(); i += stride) table << sample_row(all[i]);
  if (!all.empty() && (all.size() - 1) % stride != 0) table << sample_row(all.back());
  emit(a.common, table.str(), out);
}

}  // namespace

void add_solve_command(CLI::App& app) {
  auto* solve = app.add_subcommand("solve", "invert the impact model (push) and plan trajectories");
  solve->require_subcommand(1);

  auto pa = std::make_shared<PushArgs>();
  auto* push = solve->add_subcommand(
      "push",
      "Invert the ball-robot impact model (thesis §3.3.2.3).\n"
      "Conventions: velocities are global (x, y) in m/s. phi_s is the push-surface rotation of\n"
      "(3.7)-(3.12): a global vector v is (cos phi_s v.x - sin phi_s v.y, cos phi_s v.y + sin "
      "phi_s v.x)\n"
      "in the push frame, whose +y axis is the surface normal on the ball's side (global normal\n"
      "(sin phi_s, cos phi_s)); an arriving ball has a negative y component relative to the "
      "surface.\n"
      "Without --vr (dynamic push, (3.20) corrected, (3.24), (3.25), Vr_xp = 0): reaches V2 "
      "exactly.\n"
      "With --vr (or --method search|brute): only V2's direction is matched for that robot "
      "velocity\n"
      "(Alg. 3.1 'brute' over [0, pi) at --step, or the exact 'search'); adds direction_error "
      "(rad).\n"
      "Models: 'thesis' = (3.13)/(3.14) as printed; 'rigid' = restitution of the velocity "
      "relative\n"
      "to the moving surface. Prints a table; --json F (- = stdout) writes "
      "{\"schema\":\"mslsim.solve.push/1\",\"feasible\",\"phi_s\",\"vr\",\"v2\",...}");
  push->add_option("--v1", pa->v1, "incoming ball velocity X,Y (m/s)")
      ->required()
      ->type_name("X,Y");
  push->add_option("--v2", pa->v2,
                   "wanted outgoing ball velocity X,Y (m/s; only its direction with --vr)")
      ->required()
      ->type_name("X,Y");
  push->add_option("--vr", pa->vr,
                   "given robot velocity at impact X,Y (m/s): match V2's direction only")
      ->type_name("X,Y");
  push->add_option("--model", pa->model, "impact model: thesis or rigid")->capture_default_str();
  push->add_option(
      "--method", pa->method,
      "analytic (exact, dynamic push; default without --vr), search (exact; default with --vr) "
      "or brute (Alg. 3.1)");
  push->add_option("--step", pa->step, "Alg. 3.1 step (rad)")->capture_default_str();
  push->add_option("--e-n", pa->e_n, "normal COR in (0, 1] (default: agents.model.e_n, or 0.71)");
  push->add_option("--e-t", pa->e_t,
                   "tangential COR in [0, 1] (default: agents.model.e_t, or 0.8)");
  add_common_options(*push, pa->common, false);  // one solution: no --threads
  push->callback([pa] { run_push(*pa); });

  auto ta = std::make_shared<TrajectoryArgs>();
  auto* traj = solve->add_subcommand(
      "trajectory",
      "Plan a robot translation with |v| <= vmax and |a| <= amax (norm bounds) from one state to\n"
      "another (thesis §6.2): the fastest when --time is absent, arriving exactly at --time "
      "otherwise.\n"
      "Infeasible requests (too little time) are not errors: feasible is false, reason says why "
      "and\n"
      "the samples are the best effort (the fastest trajectory). Samples every --sample s from t = "
      "0\n"
      "to t = duration inclusive. Prints a table; --json F (- = stdout) writes "
      "{\"schema\":\"mslsim.solve.trajectory/1\",\"feasible\",\"reason\",\n"
      "\"duration\",\"samples\":[{\"t\",\"x\",\"y\",\"vx\",\"vy\"}]}");
  traj->add_option("--from", ta->from, "start state X,Y,VX,VY (m, m/s)")
      ->required()
      ->type_name("X,Y,VX,VY");
  traj->add_option("--to", ta->to, "end state X,Y,VX,VY (m, m/s)")
      ->required()
      ->type_name("X,Y,VX,VY");
  traj->add_option("--time", ta->time, "arrive exactly after this many seconds (>= 0)")
      ->type_name("S");
  traj->add_option("--vmax", ta->vmax, "speed bound (m/s; default: robot.max_speed)")
      ->type_name("V");
  traj->add_option("--amax", ta->amax, "acceleration bound (m/s^2; default: robot.max_accel)")
      ->type_name("A");
  traj->add_option("--sample", ta->sample, "sample interval (s)")
      ->capture_default_str()
      ->type_name("DT");
  add_common_options(*traj, ta->common, false);
  traj->callback([ta] { run_trajectory(*ta); });
}

}  // namespace mslsim::tools
