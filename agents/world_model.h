// One robot's worldmodel (thesis §2.2.1): its own vision merged with what team-mates share at
// the worldmodel rate. Everything inside is in the team frame (+y to the opponent goal); the
// observation is converted once, at the door.
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "agents/ball_filter.h"
#include "agents/bdf_estimator.h"
#include "agents/params.h"
#include "agents/team_frame.h"
#include "messages/messages.h"

namespace mslsim::agents {

struct RobotTrack {
  int id = 0;  // team-mates: 1..5; opponents: the vision tracking id
  bool valid = false;
  V2 pos = V2::Zero();
  V2 vel = V2::Zero();
  double theta = 0.0;  // team-mates only
  bool has_ball = false;
  double t_seen = 0.0;
};

// What a robot shares with its team-mates at the worldmodel rate.
struct SharedPacket {
  int sender = 0;
  double t = 0.0;  // when it was made
  V2 pos = V2::Zero();
  V2 vel = V2::Zero();
  double theta = 0.0;
  bool has_ball = false;
  bool ball_valid = false;
  double ball_t = 0.0;  // time the ball estimate refers to
  V2 ball_pos = V2::Zero();
  V2 ball_vel = V2::Zero();
  double ball_sigma = 0.0;
  double ball_vel_sigma = 0.0;
};

// The ball as the worldmodel believes it now.
struct BallBelief {
  bool valid = false;
  bool own = false;  // from own vision (else shared by a team-mate)
  double age = 0.0;  // s since the estimate was last corrected
  V2 pos = V2::Zero();
  V2 vel = V2::Zero();
  double z = 0.0;          // last observed height
  double sigma = 0.0;      // standard deviation of the position, m
  double vel_sigma = 0.0;  // standard deviation of the velocity, m/s
};

inline constexpr int kMaxOpponentTracks = 8;

class WorldModel {
 public:
  WorldModel() = default;
  WorldModel(Team team, int self_id, const WorldModelParams& params, const ModelParams& model,
             const RobotBelief& robot);

  // One vision frame (global frame; converted here).
  void on_observation(const Observation& obs);
  // A packet from a team-mate (already through the lossy channel).
  void on_packet(const SharedPacket& packet);
  // What this robot shares at time t.
  SharedPacket make_packet(double t) const;
  // Advance derived state to time t (ball belief, possession, the intercepted flag).
  void update(double t);
  // Only the own pose brought to time t (what the motion layer needs between strategy ticks);
  // update(t) does this too.
  void advance_self(double t);

  // The referee placed the ball at `pos` (team frame) at time t (START): that is known exactly,
  // and every sighting captured before is stale.
  void ball_placed(double t, const V2& pos);
  // A team-mate kicked the ball at `t_kick` (the team knows its own kicks): see BallFilter::kicked.
  void ball_kicked(double t_kick, double now);
  // A new pass or shot of ours starts: the intercepted flag re-arms.
  void clear_intercepted() { intercepted_ = false; }

  int self_id() const { return self_id_; }
  const TeamFrame& frame() const { return frame_; }
  bool self_valid() const { return self_valid_; }
  V2 self_pos() const { return self_pos_; }
  V2 self_vel() const { return self_vel_; }
  double self_theta() const { return self_theta_; }
  double self_omega() const { return self_omega_; }
  bool has_ball() const { return has_ball_; }

  const BallBelief& ball() const { return ball_; }
  // The ball's deceleration in use: the belief, or the online estimate when configured.
  double bdf() const;
  std::optional<double> bdf_estimate() const { return bdf_estimator_.estimate(); }
  int bdf_segments() const { return bdf_estimator_.segments(); }

  // Team-mates indexed by id - 1 (self included, from own state).
  const std::array<RobotTrack, kRobotsPerTeam>& teammates() const { return mates_; }
  const std::array<RobotTrack, kMaxOpponentTracks>& opponents() const { return opponents_; }

  // The ball is under an opponent's control now / was taken by one since the flag was cleared
  // (thesis §3.3.2.1, finished condition 1).
  bool opponent_controls_ball() const { return opponent_control_; }
  bool intercepted_by_opponent() const { return intercepted_; }
  // A team-mate (or self) holds the ball.
  std::optional<int> teammate_with_ball() const;

 private:
  double ball_sigma(double dist) const;
  void track(RobotTrack& tr, const V2& pos, double t);

  Team team_ = Team::Home;
  TeamFrame frame_{Team::Home};
  int self_id_ = 0;
  WorldModelParams params_{};
  ModelParams model_{};
  RobotBelief robot_{};

  bool self_valid_ = false;
  double self_t_ = 0.0;       // capture time of the last own-pose observation
  V2 seen_pos_ = V2::Zero();  // the own pose as last observed (self_pos_ is it brought to now)
  double seen_theta_ = 0.0;
  V2 self_pos_ = V2::Zero();
  V2 self_vel_ = V2::Zero();
  double self_theta_ = 0.0;
  double self_omega_ = 0.0;
  bool has_ball_ = false;

  BallFilter filter_;
  BdfEstimator bdf_estimator_;
  double ball_z_ = 0.0;
  double t_ball_seen_ = -1.0;
  SharedPacket best_shared_ball_{};
  bool shared_ball_valid_ = false;
  double ball_ignore_before_ = -1.0;  // ball sightings captured before this are stale
  BallBelief ball_;

  std::array<RobotTrack, kRobotsPerTeam> mates_{};
  std::array<SharedPacket, kRobotsPerTeam> packets_{};
  std::array<bool, kRobotsPerTeam> packet_valid_{};
  std::array<RobotTrack, kMaxOpponentTracks> opponents_{};

  bool opponent_control_ = false;
  bool intercepted_ = false;
  double t_ = 0.0;
};

// Team communication (thesis §2.2.1): every robot in play sends its packet to each team-mate,
// in id order; `lost()` draws whether one packet is lost on the way.
template <class Lost>
void share_packets(std::array<WorldModel, kRobotsPerTeam>& wm,
                   const std::array<bool, kRobotsPerTeam>& active, double t, Lost&& lost) {
  for (int i = 0; i < kRobotsPerTeam; ++i) {
    if (!active[i]) continue;
    const SharedPacket packet = wm[i].make_packet(t);
    for (int j = 0; j < kRobotsPerTeam; ++j)
      if (j != i && !lost()) wm[j].on_packet(packet);
  }
}

}  // namespace mslsim::agents
