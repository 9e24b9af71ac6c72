// The team's senses (thesis §2.2.2): each robot's own worldmodel fed by its observations, shared
// with its team-mates at agents.rates.worldmodel_hz through a channel that loses
// agents.worldmodel.packet_loss of the packets, and each robot's scene of a strategy tick. A robot
// is in play while it was seen within agents.worldmodel.robot_timeout.
#pragma once

#include <array>
#include <cstdint>
#include <random>

#include "agents/scene.h"
#include "agents/world_model.h"

namespace mslsim::agents {

struct TeamSensing {
  TeamSensing(Team t, const AgentParams& p, const FieldGeometry& field, std::uint64_t seed);

  // An observation of robot obs.id (1..kRobotsPerTeam) of this team.
  void on_observation(const Observation& obs);
  // A strategy tick at `t`: team communication when due, each robot in play's worldmodel brought
  // to t and its scene built (`command_period`: how long its commands hold). The coordinator: the
  // lowest id in play, 0 when none is.
  int update(double t, double command_period);

  // START put the ball back on its spot `ball`: what the robots saw of it before is stale.
  void ball_placed(double t, const V2& ball) {
    for (auto& w : wm) w.ball_placed(t, ball);
  }
  // A pass kicked at `t_kick` (seen at `now`): no opponent has intercepted it; `restart_filters`:
  // the ball the filters held still is moving now.
  void ball_kicked(double t_kick, double now, bool restart_filters) {
    for (auto& w : wm) {
      w.clear_intercepted();
      if (restart_filters) w.ball_kicked(t_kick, now);
    }
  }

  // When the next team packets are due (s; agents.rates.worldmodel_hz).
  double next_share() const { return next_share_; }

  std::array<WorldModel, kRobotsPerTeam> wm;
  std::array<double, kRobotsPerTeam> last_obs{};  // s: when each robot was last seen
  std::array<bool, kRobotsPerTeam> active{};
  std::array<Scene, kRobotsPerTeam> scene;

 private:
  double uniform() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }

  const AgentParams* p_;
  const FieldGeometry* field_;
  std::mt19937_64 rng_;  // team communication's packet loss
  double next_share_ = 0.0;
};

}  // namespace mslsim::agents
