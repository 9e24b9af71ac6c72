#include "matches/plugin/plugin_team.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

namespace mslsim {

nlohmann::json plugin_clamp_event_json(Team team, const PluginClamp& c) {
  return {{"t", c.t},
          {"kind", "plugin_clamp"},
          {"team", std::string(to_string(team))},
          {"id", c.id},
          {"field", c.field},
          {"value", std::isfinite(c.value) ? nlohmann::json(c.value) : nlohmann::json(nullptr)},
          {"to", c.to}};
}

double clamp_command(double value, double lo, double hi, bool& clamped) {
  const double v = std::clamp(std::isnan(value) ? 0.0 : value, lo, hi);
  clamped = std::isnan(value) || v != value;
  return v;
}

PluginTeam::PluginTeam(std::shared_ptr<const PluginLibrary> library, const PluginTeamSetup& setup)
    : library_(std::move(library)), setup_(setup), site_{setup.name, library_->path()} {
  mslsim_plugin_setup s{};
  s.abi_version = MSLSIM_PLUGIN_ABI_VERSION;
  s.team = setup.team == Team::Home ? 0 : 1;
  s.seed = setup.seed;
  s.episode = setup.episode;
  s.field_length = setup.field.length;
  s.field_width = setup.field.width;
  s.goal_width = setup.field.goal_width;
  s.penalty_area_depth = setup.field.penalty_area_depth;
  s.penalty_area_width = setup.field.penalty_area_width;
  s.max_speed = setup.robot.max_speed;
  s.max_omega = setup.robot.max_omega;
  s.max_kick_speed = setup.robot.max_kick_speed;
  s.strategy_hz = setup.strategy_hz;
  int refused = 0;
  {
    const PluginCallGuard guard(site_, "mslsim_plugin_create");
    refused = library_->create()(&s, &plugin_);
  }
  if (refused != 0)
    throw std::runtime_error("plugin team '" + setup.name + "' (" +
                             std::string(to_string(setup.team)) + ", '" + library_->path() +
                             "'): mslsim_plugin_create refused");
  input_.last_command.kind = MSLSIM_STOP;
  input_.last_command.team = -1;
  input_.last_command.t = -1.0;
  for (int i = 0; i < kRobotsPerTeam; ++i) {
    input_.robots[i].id = i + 1;
    input_.packets[i].id = i + 1;
  }
}

PluginTeam::~PluginTeam() {
  if (!plugin_.destroy) return;
  const PluginCallGuard guard(site_, "destroy");
  plugin_.destroy(plugin_.self);
}

agents::Skill PluginTeam::choose_corner(const agents::CornerDecisionRecord& d) {
  mslsim_corner_decision c{};
  c.t = d.t;
  c.at_setup = d.at_setup ? 1 : 0;
  c.free_choice_push = d.free_choice == agents::Skill::Push ? 1 : 0;
  c.push_rank = d.push_rank;
  c.pass_rank = d.pass_rank;
  c.push_soft = d.push_soft;
  c.pass_soft = d.pass_soft;
  c.push_failed = d.failed;
  c.episode = static_cast<std::int32_t>(setup_.episode);
  c.seed = setup_.seed;
  const PluginCallGuard guard(site_, "choose_corner");
  return plugin_.choose_corner(plugin_.self, &c) != 0 ? agents::Skill::Push : agents::Skill::Pass;
}

void PluginTeam::on_refbox(const RefboxCommand& command) {
  mslsim_refbox& r = input_.last_command;
  r.kind = static_cast<std::int32_t>(command.kind);
  r.team = command.team ? (*command.team == Team::Home ? 0 : 1) : -1;
  r.ball_x = command.ball.x;
  r.ball_y = command.ball.y;
  r.t = command.t;
  if (!plugin_.on_refbox) return;
  const PluginCallGuard guard(site_, "on_refbox");
  plugin_.on_refbox(plugin_.self, &r);
}

void PluginTeam::on_observation(const Observation& obs) {
  mslsim_observation& o = input_.robots[obs.id - 1];
  o.fresh = 1;
  o.valid = 1;
  o.t_capture = obs.t_capture;
  o.x = obs.self.x;
  o.y = obs.self.y;
  o.theta = obs.self.theta;
  o.vx = obs.self_velocity.x;
  o.vy = obs.self_velocity.y;
  o.omega = obs.self_omega;
  o.has_ball = obs.has_ball ? 1 : 0;
  o.ball_seen = obs.ball_seen ? 1 : 0;
  o.ball_x = obs.ball.x;
  o.ball_y = obs.ball.y;
  o.ball_z = obs.ball_z;
  o.seen_count =
      static_cast<std::int32_t>(std::min<std::size_t>(obs.robots.size(), MSLSIM_MAX_SEEN_ROBOTS));
  for (int k = 0; k < o.seen_count; ++k) {
    const ObservedRobot& r = obs.robots[static_cast<std::size_t>(k)];
    o.seen[k] = {r.team == Team::Home ? 0 : 1, r.id, r.x, r.y, r.theta};
  }
  mslsim_team_packet& p = input_.packets[obs.id - 1];
  p = {obs.id, 1, o.x, o.y, o.theta, o.has_ball, o.ball_seen, o.ball_x, o.ball_y};
}

DriveCommand PluginTeam::command_of(const mslsim_robot_command& c, int id, double t) {
  const engine::RobotParams& r = setup_.robot;
  DriveCommand d;
  auto take = [&](double value, double lo, double hi, const char* field) {
    bool clamped = false;
    const double v = clamp_command(value, lo, hi, clamped);
    if (clamped) clamps_.push_back({t, id, field, value, v});
    return v;
  };
  d.vx = take(c.vx, -r.max_speed, r.max_speed, "vx");
  d.vy = take(c.vy, -r.max_speed, r.max_speed, "vy");
  d.omega = take(c.omega, -r.max_omega, r.max_omega, "omega");
  d.handler_on = c.handler_on != 0;
  d.kick = c.kick != 0;
  d.kick_speed = take(c.kick_speed, 0.0, r.max_kick_speed, "kick_speed");
  d.kick_lob_angle = take(c.kick_lob_angle, 0.0, 0.5 * std::numbers::pi, "kick_lob_angle");
  return d;
}

std::array<DriveCommand, kRobotsPerTeam> PluginTeam::tick(double t) {
  if (t + 1e-12 < next_tick_) return held_;
  next_tick_ = std::max(next_tick_ + 1.0 / setup_.strategy_hz, t);
  input_.t = t;
  mslsim_robot_command out[MSLSIM_ROBOTS_PER_TEAM] = {};
  {
    const PluginCallGuard guard(site_, "tick");
    plugin_.tick(plugin_.self, &input_, out);
  }
  for (int i = 0; i < kRobotsPerTeam; ++i) {
    held_[static_cast<std::size_t>(i)] = command_of(out[i], i + 1, t);
    input_.robots[i].fresh = 0;
  }
  return held_;
}

std::vector<PluginClamp> PluginTeam::take_clamps() { return std::exchange(clamps_, {}); }

}  // namespace mslsim
