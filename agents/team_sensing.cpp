#include "agents/team_sensing.h"

#include <algorithm>
#include <limits>

#include "messages/seed_mix.h"

namespace mslsim::agents {

TeamSensing::TeamSensing(Team t, const AgentParams& p, const FieldGeometry& field,
                         std::uint64_t seed)
    : p_(&p), field_(&field), rng_(seed ^ team_key(t)) {
  for (int i = 0; i < kRobotsPerTeam; ++i) {
    wm[i] = WorldModel(t, i + 1, p.worldmodel, p.model, p.robot);
    last_obs[i] = -std::numeric_limits<double>::infinity();
    scene[i].opponents.reserve(2 * kRobotsPerTeam);
    scene[i].obstacles.reserve(kMaxOpponentTracks + kRobotsPerTeam);
    scene[i].obstacle_vel.reserve(kMaxOpponentTracks + kRobotsPerTeam);
  }
}

void TeamSensing::on_observation(const Observation& obs) {
  wm[obs.id - 1].on_observation(obs);
  last_obs[obs.id - 1] = std::max(last_obs[obs.id - 1], obs.t_capture);
}

int TeamSensing::update(double t, double command_period) {
  const AgentParams& p = *p_;
  if (t >= next_share_) {
    next_share_ = t + 1.0 / p.rates.worldmodel_hz;
    share_packets(wm, active, t, [&] { return uniform() < p.worldmodel.packet_loss; });
  }
  for (int i = 0; i < kRobotsPerTeam; ++i) {
    active[i] = t - last_obs[i] <= p.worldmodel.robot_timeout;
    if (!active[i]) continue;
    wm[i].update(t);
    build_scene(scene[i], wm[i], t, p, *field_);
    scene[i].command_period = command_period;
  }
  int coordinator = 0;
  for (int i = kRobotsPerTeam; i >= 1; --i)
    if (active[i - 1]) coordinator = i;
  return coordinator;
}

}  // namespace mslsim::agents
