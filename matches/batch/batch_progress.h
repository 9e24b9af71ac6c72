// Progress lines on stderr, at most every corner.progress_interval seconds of wall time and once
// at the end: a batch's pieces (corners, sweeps, tournaments),
//   "corners: 120 of 900 episodes (300 situations x 3 strategies), 41.2 episodes/s, ETA 19 s"
//   "tournament: 14 of 60 games (12 from the ledger), 0.4 games/s, ETA 1 min 55 s"
// and a match's simulated time,
//   "match: 120 of 602 s simulated, 180x real time, ETA 3 s".
// Pieces a resumed ledger held count as done; the pace and the ETA are those of the pieces
// played by this run.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace mslsim {

// Seconds of the steady clock since `t`.
inline double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// The text of one line (pure, for tests): `done` of `total` `unit`, then `detail` in brackets
// when given, the rate (`played` per wall second, `played` < 0 meaning `done`: "UNIT/s", or
// "Nx real time" when `real_time`: done is simulated seconds) and what is left at that rate
// ("ETA 19 s", "ETA 3 min 05 s", "ETA 1 h 02 min"), or "done in W s" once done reaches total.
std::string progress_text(const std::string& label, double done, double total,
                          const std::string& unit, const std::string& detail, bool real_time,
                          double wall_s, double played = -1.0);

// What a corner batch's episodes are made of: "300 situations x 3 strategies", with
// "4 grid points x " before it for a sweep, " x 8 draws" after the situations with --draws
// (singulars for one).
std::string corner_batch_detail(std::int64_t situations, std::int64_t strategies,
                                std::int64_t grid_points = 1, std::int64_t draws = 1);

class BatchProgressLine {
 public:
  // `unit`: what a piece is ("episodes", "games"); `from_ledger`: pieces already done by an
  // earlier run; `detail`: what the total is made of, e.g. "300 situations x 3 strategies".
  BatchProgressLine(std::string label, std::int64_t total, double interval_s,
                    std::string unit = "episodes", std::int64_t from_ledger = 0,
                    std::string detail = "");
  void count(std::int64_t done_now);

 private:
  std::string label_, unit_, detail_;
  std::int64_t total_ = 0, done_ = 0, from_ledger_ = 0;
  double interval_s_ = 1.0;
  std::chrono::steady_clock::time_point start_, last_;
};

// A match's progress by its simulated time against the time it will take (two halves and the
// break between them).
class MatchProgressLine {
 public:
  MatchProgressLine(double total_s, double interval_s);
  void at(double simulated_s);      // a line when the interval has passed
  void finish(double simulated_s);  // the last line

 private:
  void print(double simulated_s, bool last);
  double total_s_ = 0.0, interval_s_ = 1.0;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace mslsim
