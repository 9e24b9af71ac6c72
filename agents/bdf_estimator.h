// Online estimate of the ball's rolling deceleration from observed free rolling, as the thesis
// suggests for calibrating a new field (§3.3.2.2). Independent of the filter's belief: each
// segment of free rolling is fitted with x(t) = x0 + v0 t + a t^2 / 2 per axis on the raw
// measurements, and BDF = a . v / |v| (negative). Segments combine by inverse variance, which
// for a least-squares quadratic grows with N T^4.
#pragma once

#include <array>
#include <optional>

#include "agents/params.h"
#include "agents/team_frame.h"

namespace mslsim::agents {

class BdfEstimator {
 public:
  BdfEstimator() = default;
  explicit BdfEstimator(const WorldModelParams& params) : params_(params) {}

  // A raw ball measurement while the ball rolls freely (the caller checks clearance from
  // robots and that the ball is on the floor), with the filter's speed at that moment.
  void add(double t, const V2& z, double filtered_speed);
  // Something disturbed the rolling (a kick, a bounce, the ball near a robot or lost).
  void interrupt();

  std::optional<double> estimate() const;
  int segments() const { return segments_; }

 private:
  void close_segment();

  static constexpr int kCapacity = 512;  // samples of one segment (7.5 s at 68 Hz)
  WorldModelParams params_{};
  std::array<double, kCapacity> t_{}, x_{}, y_{};
  int n_ = 0;
  double weighted_sum_ = 0.0;
  double weight_ = 0.0;
  int segments_ = 0;
};

}  // namespace mslsim::agents
