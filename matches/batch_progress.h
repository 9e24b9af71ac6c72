// A batch's progress line on stderr (corners, sweeps): "corners: 120/300 episodes, 41.2 /s", at
// most every corner.progress_interval seconds of wall time, and once at the end.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace mslsim {

class BatchProgressLine {
 public:
  BatchProgressLine(std::string label, std::int64_t total, double interval_s);
  void count(std::int64_t done_now);

 private:
  std::string label_;
  std::int64_t total_ = 0, done_ = 0;
  double interval_s_ = 1.0;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace mslsim
