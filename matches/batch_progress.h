// A batch's progress line on stderr (corners, sweeps, tournaments), at most every
// corner.progress_interval seconds of wall time, and once at the end:
//   corners: 120/300 episodes, 41.2 /s, ETA 4s
//   tournament: 14/60 games (12 from the ledger), 0.42 /s, ETA 1m50s
// Pieces a resumed ledger held count as done; the pace and the ETA are those of the pieces
// played by this run.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace mslsim {

class BatchProgressLine {
 public:
  BatchProgressLine(std::string label, std::int64_t total, double interval_s, std::string unit = "episodes",
                    std::int64_t from_ledger = 0);
  void count(std::int64_t done_now);

 private:
  std::string label_, unit_;
  std::int64_t total_ = 0, done_ = 0, from_ledger_ = 0;
  double interval_s_ = 1.0;
  std::chrono::steady_clock::time_point start_, last_;
};

// "7s", "1m54s", "2h05m": a duration for a person (the ETA).
std::string duration_text(double seconds);

}  // namespace mslsim
