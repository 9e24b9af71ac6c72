#include "agents/world_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mslsim::agents {

WorldModel::WorldModel(Team team, int self_id, const WorldModelParams& params,
                       const ModelParams& model, const RobotBelief& robot)
    : team_(team),
      frame_(team),
      self_id_(self_id),
      params_(params),
      model_(model),
      robot_(robot),
      filter_(params, model.bdf),
      bdf_estimator_(params) {
  for (int i = 0; i < kRobotsPerTeam; ++i) mates_[i].id = i + 1;
}

double WorldModel::bdf() const {
  if (params_.bdf_estimate_use) {
    if (const auto e = bdf_estimator_.estimate()) return *e;
  }
  return model_.bdf;
}

double WorldModel::ball_sigma(double d) const {
  return params_.ball_sigma_a * d * d + params_.ball_sigma_b * d + params_.ball_sigma_c;
}

// An alpha-beta tracker (Benedict-Bordner: beta = alpha^2 / (2 - alpha)) for robots, whose
// velocity is not observed: a plain difference of noisy positions would be far too noisy.
void WorldModel::track(RobotTrack& tr, const V2& pos, double t) {
  const double dt = t - tr.t_seen;
  if (!tr.valid || dt <= 0.0 || dt > params_.robot_timeout) {
    tr.pos = pos;
    tr.vel = V2::Zero();
  } else {
    const double alpha = params_.robot_smoothing;
    const double beta = alpha * alpha / (2.0 - alpha);
    const V2 predicted = tr.pos + tr.vel * dt;
    const V2 r = pos - predicted;
    tr.pos = predicted + alpha * r;
    tr.vel += (beta / dt) * r;
  }
  tr.valid = true;
  tr.t_seen = t;
}

void WorldModel::on_observation(const Observation& obs) {
  const double t = obs.t_capture;
  self_valid_ = true;
  self_t_ = t;
  seen_pos_ = self_pos_ = frame_.point(obs.self.x, obs.self.y);
  seen_theta_ = self_theta_ = frame_.heading(obs.self.theta);
  self_vel_ = frame_.vector(obs.self_velocity);
  self_omega_ = obs.self_omega;
  has_ball_ = obs.has_ball;
  RobotTrack& me = mates_[self_id_ - 1];
  me.valid = true;
  me.pos = self_pos_;
  me.vel = self_vel_;
  me.theta = self_theta_;
  me.has_ball = has_ball_;
  me.t_seen = t;

  for (const ObservedRobot& r : obs.robots) {
    const V2 p = frame_.point(r.x, r.y);
    if (r.team == team_) {
      if (r.id < 1 || r.id > kRobotsPerTeam || r.id == self_id_) continue;
      RobotTrack& m = mates_[r.id - 1];
      if (t >= m.t_seen) {
        track(m, p, t);
        m.theta = frame_.heading(r.theta);
      }
      continue;
    }
    // Opponents: the same tracking id, else a free slot, else the stalest one.
    RobotTrack* slot = nullptr;
    for (RobotTrack& o : opponents_)
      if (o.valid && o.id == r.id) slot = &o;
    if (slot == nullptr) {
      double oldest = std::numeric_limits<double>::infinity();
      for (RobotTrack& o : opponents_) {
        const double age = o.valid ? o.t_seen : -std::numeric_limits<double>::infinity();
        if (age < oldest) {
          oldest = age;
          slot = &o;
        }
      }
      slot->valid = false;
      slot->id = r.id;
    }
    track(*slot, p, t);
  }

  if (has_ball_) {
    const V2 dir(std::cos(self_theta_), std::sin(self_theta_));
    filter_.hold(t, self_pos_ + dir * (robot_.front_offset + robot_.ball_radius), self_vel_);
    bdf_estimator_.interrupt();
    t_ball_seen_ = t;
    ball_z_ = 0.0;
  } else if (obs.ball_seen && t >= ball_ignore_before_) {
    filter_.set_bdf(bdf());
    const V2 z = frame_.point(obs.ball);
    const bool jumped = filter_.update(t, z, ball_sigma((z - self_pos_).norm()));
    ball_z_ = obs.ball_z;
    t_ball_seen_ = t;
    // Free rolling only: on the floor, no kick or bounce, away from every robot.
    double nearest = (z - self_pos_).norm();
    for (const RobotTrack& m : mates_)
      if (m.valid) nearest = std::min(nearest, (z - m.pos).norm());
    for (const RobotTrack& o : opponents_)
      if (o.valid) nearest = std::min(nearest, (z - o.pos).norm());
    if (jumped || obs.ball_z > 0.0 || nearest < params_.bdf_estimate_clearance) {
      bdf_estimator_.interrupt();
    } else {
      bdf_estimator_.add(t, z, filter_.predict(t).vel.norm());
    }
  }
}

void WorldModel::ball_placed(double t, const V2& pos) {
  filter_.hold(t, pos, V2::Zero());
  t_ball_seen_ = t;
  ball_z_ = 0.0;
  bdf_estimator_.interrupt();
  shared_ball_valid_ = false;
  ball_ignore_before_ = t;
}

void WorldModel::ball_kicked(double t_kick, double now) {
  filter_.kicked(now - t_kick);
  bdf_estimator_.interrupt();
}

void WorldModel::on_packet(const SharedPacket& packet) {
  if (packet.sender < 1 || packet.sender > kRobotsPerTeam || packet.sender == self_id_) return;
  const int i = packet.sender - 1;
  if (packet_valid_[i] && packet.t < packets_[i].t) return;
  packets_[i] = packet;
  packet_valid_[i] = true;
}

SharedPacket WorldModel::make_packet(double t) const {
  SharedPacket p;
  p.sender = self_id_;
  p.t = t;
  p.pos = self_pos_;
  p.vel = self_vel_;
  p.theta = self_theta_;
  p.has_ball = has_ball_;
  const bool own_fresh = filter_.initialised() && t - t_ball_seen_ <= params_.ball_lost_timeout;
  p.ball_valid = own_fresh;
  if (own_fresh) {
    p.ball_t = filter_.time();
    const BallMotionEstimate b = filter_.predict(filter_.time());
    p.ball_pos = b.pos;
    p.ball_vel = b.vel;
    p.ball_sigma = filter_.position_sigma();
    p.ball_vel_sigma = filter_.velocity_sigma();
  }
  return p;
}

void WorldModel::advance_self(double t) {
  // The own pose is a vision latency old: bring it to now with its own velocity, as a robot's
  // odometry would (a controller acting on a 0.1 s old pose overshoots every target).
  if (!self_valid_) return;
  const double lag = std::clamp(t - self_t_, 0.0, params_.robot_timeout);
  self_pos_ = seen_pos_ + self_vel_ * lag;
  self_theta_ = wrap_angle(seen_theta_ + self_omega_ * lag);
  RobotTrack& me = mates_[self_id_ - 1];
  me.pos = self_pos_;
  me.theta = self_theta_;
}

void WorldModel::update(double t) {
  t_ = t;
  advance_self(t);
  // Team-mates: a shared self-pose is better than a sighting, when it is newer.
  for (int i = 0; i < kRobotsPerTeam; ++i) {
    if (i == self_id_ - 1) continue;
    RobotTrack& m = mates_[i];
    if (packet_valid_[i] && packets_[i].t >= m.t_seen) {
      const SharedPacket& p = packets_[i];
      m.valid = true;
      m.pos = p.pos + p.vel * (t - p.t);
      m.vel = p.vel;
      m.theta = p.theta;
      m.has_ball = p.has_ball;
      m.t_seen = p.t;
    }
    if (m.valid && t - m.t_seen > params_.robot_timeout) m.valid = false;
  }
  for (RobotTrack& o : opponents_)
    if (o.valid && t - o.t_seen > params_.robot_timeout) o.valid = false;

  // The ball: own vision while fresh, else the freshest estimate a team-mate shared.
  ball_ = {};
  const double d = bdf();
  if (filter_.initialised() && t - t_ball_seen_ <= params_.ball_lost_timeout) {
    const BallMotionEstimate b = filter_.predict(t);
    // The position's sigma brought to now: the velocity's uncertainty over the prediction.
    const double lead = std::max(0.0, t - filter_.time());
    const double ps = filter_.position_sigma(), vs = filter_.velocity_sigma();
    ball_ = {true, true, t - t_ball_seen_, b.pos, b.vel, ball_z_, std::hypot(ps, lead * vs), vs};
  } else {
    const SharedPacket* best = nullptr;
    for (int i = 0; i < kRobotsPerTeam; ++i) {
      if (!packet_valid_[i] || !packets_[i].ball_valid) continue;
      if (t - packets_[i].ball_t > params_.ball_lost_timeout ||
          packets_[i].ball_t < ball_ignore_before_)
        continue;
      if (best == nullptr || packets_[i].ball_t > best->ball_t) best = &packets_[i];
    }
    if (best != nullptr) {
      const BallMotionEstimate b = roll_ball({best->ball_pos, best->ball_vel}, d, t - best->ball_t);
      ball_ = {true,  false, t - best->ball_t, b.pos,
               b.vel, 0.0,   best->ball_sigma, best->ball_vel_sigma};
    }
  }

  // Possession by an opponent (thesis §3.3.2.1 condition 1: the "intercepted" flag).
  opponent_control_ = false;
  // A ball in flight higher than a handler takes (a lob) is nobody's, whoever it flies over.
  if (ball_.valid && ball_.z < robot_.ball_radius) {
    for (const RobotTrack& o : opponents_) {
      if (!o.valid) continue;
      if ((ball_.pos - o.pos).norm() < params_.intercept_radius &&
          (ball_.vel - o.vel).norm() < params_.intercept_rel_speed)
        opponent_control_ = true;
    }
  }
  if (opponent_control_) intercepted_ = true;
  if (teammate_with_ball()) intercepted_ = false;
}

std::optional<int> WorldModel::teammate_with_ball() const {
  if (has_ball_) return self_id_;
  for (const RobotTrack& m : mates_)
    if (m.valid && m.has_ball) return m.id;
  return std::nullopt;
}

}  // namespace mslsim::agents
