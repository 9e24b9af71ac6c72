#include "matches/batch/batch_progress.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

namespace mslsim {

namespace {

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// "0.4 s", "19 s", "3 min 05 s", "1 h 02 min": what a person reads at a glance.
std::string duration_text(double s) {
  s = std::max(0.0, s);
  const auto whole = static_cast<long long>(std::llround(s));
  char buf[64];
  if (s < 9.95)
    std::snprintf(buf, sizeof buf, "%.1f s", s);
  else if (whole < 60)
    std::snprintf(buf, sizeof buf, "%lld s", whole);
  else if (whole < 3600)
    std::snprintf(buf, sizeof buf, "%lld min %02lld s", whole / 60, whole % 60);
  else
    std::snprintf(buf, sizeof buf, "%lld h %02lld min", whole / 3600, whole % 3600 / 60);
  return buf;
}

}  // namespace

std::string progress_text(const std::string& label, double done, double total,
                          const std::string& unit, const std::string& detail, bool real_time,
                          double wall_s, double played) {
  std::string text = label + ": " + fixed(done, 0) + " of " + fixed(total, 0) + " " + unit;
  if (!detail.empty()) text += " (" + detail + ")";
  const double rate = wall_s > 0.0 ? (played < 0.0 ? done : played) / wall_s : 0.0;
  text += ", " + (real_time ? fixed(rate, 0) + "x real time" : fixed(rate, 1) + " " + unit + "/s");
  if (done >= total)
    text += ", done in " + duration_text(wall_s);
  else if (rate > 0.0)
    text += ", ETA " + duration_text((total - done) / rate);
  else
    text += ", ETA unknown";
  return text;
}

std::string corner_batch_detail(std::int64_t situations, std::int64_t strategies,
                                std::int64_t grid_points, std::int64_t draws) {
  const auto counted = [](std::int64_t n, const char* one, const char* many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
  };
  std::string text = counted(situations, "situation", "situations") + " x ";
  if (draws != 1) text += counted(draws, "draw", "draws") + " x ";
  text += counted(strategies, "strategy", "strategies");
  if (grid_points != 1) text = counted(grid_points, "grid point", "grid points") + " x " + text;
  return text;
}

BatchProgressLine::BatchProgressLine(std::string label, std::int64_t total, double interval_s,
                                     std::string unit, std::int64_t from_ledger, std::string detail)
    : label_(std::move(label)),
      unit_(std::move(unit)),
      detail_(std::move(detail)),
      total_(total),
      done_(from_ledger),
      from_ledger_(from_ledger),
      interval_s_(interval_s),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

void BatchProgressLine::count(std::int64_t done_now) {
  done_ += done_now;
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_).count() < interval_s_ && done_ != total_) return;
  last_ = now;
  std::string detail = detail_;
  if (from_ledger_ > 0)
    detail += (detail.empty() ? "" : ", ") + std::to_string(from_ledger_) + " from the ledger";
  std::cerr << progress_text(label_, static_cast<double>(done_), static_cast<double>(total_), unit_,
                             detail, false, seconds_since(start_),
                             static_cast<double>(done_ - from_ledger_))
            << "\n";
}

MatchProgressLine::MatchProgressLine(double total_s, double interval_s)
    : total_s_(total_s),
      interval_s_(interval_s),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

void MatchProgressLine::at(double simulated_s) {
  if (seconds_since(last_) < interval_s_) return;
  print(simulated_s, false);
}

void MatchProgressLine::finish(double simulated_s) { print(simulated_s, true); }

void MatchProgressLine::print(double simulated_s, bool last) {
  last_ = std::chrono::steady_clock::now();
  // The estimate of the total is the clock's; a match that ran longer ends at its own time.
  const double total = last ? simulated_s : std::max(total_s_, simulated_s + 1.0);
  std::cerr << progress_text("match", simulated_s, total, "s simulated", "", true,
                             seconds_since(start_))
            << "\n";
}

}  // namespace mslsim
