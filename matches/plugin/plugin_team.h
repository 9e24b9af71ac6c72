// A plugin team in the match loop (docs/plugins.md): the plugin's functions behind the agents'
// TeamController (the whole team) and CornerChooser (the corner play alone). It is given, at the
// strategy rate (agents.rates.strategy_hz), each robot's latest observation, the team packets and
// the referee's last command, and its commands are held between its ticks. Commands that are not
// finite or exceed the robots' limits are clamped and reported (take_clamps) for the log's
// "plugin_clamp" events.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "agents/agents.h"
#include "agents/plugin/mslsim_plugin.h"
#include "agents/team_controller.h"
#include "engine/engine.h"
#include "matches/plugin/plugin_guard.h"
#include "matches/plugin/plugin_library.h"
#include "messages/field_geometry.h"

namespace mslsim {

struct PluginTeamSetup {
  Team team = Team::Home;
  std::string name;  // the team's name (a crash of its plugin names it: plugin_guard.h)
  std::uint64_t seed = 0, episode = 0;
  FieldGeometry field;
  engine::RobotParams robot;
  double strategy_hz = 0.0;
};

// One clamped value of a command: the robot, which field, what it was and what was driven.
struct PluginClamp {
  double t = 0.0;
  int id = 0;
  std::string field;  // vx, vy, omega, kick_speed, kick_lob_angle
  double value = 0.0, to = 0.0;
};

// The log's event of a clamped value (docs/plugins.md): {"t", "kind": "plugin_clamp", "team", "id",
// "field", "value" (null when NaN), "to"}.
nlohmann::json plugin_clamp_event_json(Team team, const PluginClamp& clamp);

// The value in [lo, hi], NaN as 0 (then clamped too); true in `clamped` when it changed.
double clamp_command(double value, double lo, double hi, bool& clamped);

class PluginTeam : public agents::TeamController {
 public:
  // Calls the plugin's mslsim_plugin_create; std::runtime_error naming the team and the file when
  // it refuses. Every call into the plugin runs under a PluginCallGuard (a crash ends the run
  // naming the team).
  PluginTeam(std::shared_ptr<const PluginLibrary> library, const PluginTeamSetup& setup);
  ~PluginTeam() override;
  PluginTeam(const PluginTeam&) = delete;
  PluginTeam& operator=(const PluginTeam&) = delete;

  bool drives() const { return plugin_.tick != nullptr; }
  bool chooses_corner() const { return plugin_.choose_corner != nullptr; }
  agents::Skill choose_corner(const agents::CornerDecisionRecord& decision);

  void on_refbox(const RefboxCommand& command) override;
  void on_observation(const Observation& obs) override;
  std::array<DriveCommand, kRobotsPerTeam> tick(double t) override;

  std::vector<PluginClamp> take_clamps();

 private:
  DriveCommand command_of(const mslsim_robot_command& c, int id, double t);
  std::shared_ptr<const PluginLibrary> library_;
  PluginTeamSetup setup_;
  PluginSite site_;  // every call into the plugin is guarded (plugin_guard.h)
  mslsim_plugin plugin_{};
  mslsim_team_input input_{};
  std::array<DriveCommand, kRobotsPerTeam> held_{};
  double next_tick_ = 0.0;
  std::vector<PluginClamp> clamps_;
};

}  // namespace mslsim
