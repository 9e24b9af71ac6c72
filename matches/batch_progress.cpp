#include "matches/batch_progress.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace mslsim {

BatchProgressLine::BatchProgressLine(std::string label, std::int64_t total, double interval_s, std::string unit,
                                     std::int64_t from_ledger)
    : label_(std::move(label)), unit_(std::move(unit)), total_(total), done_(from_ledger), from_ledger_(from_ledger),
      interval_s_(interval_s), start_(std::chrono::steady_clock::now()), last_(start_) {}

void BatchProgressLine::count(std::int64_t done_now) {
  done_ += done_now;
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_).count() < interval_s_ && done_ != total_) return;
  last_ = now;
  const double wall = std::chrono::duration<double>(now - start_).count();
  const double rate = wall > 0 ? static_cast<double>(done_ - from_ledger_) / wall : 0.0;
  std::ostringstream line;
  line << label_ << ": " << done_ << "/" << total_ << " " << unit_;
  if (from_ledger_ > 0) line << " (" << from_ledger_ << " from the ledger)";
  // Games go at a fraction of one a second, episodes at tens: two decimals below 10.
  line << ", " << std::fixed << std::setprecision(rate < 10 ? 2 : 1) << rate << " /s, ETA "
       << (rate > 0 ? duration_text(static_cast<double>(total_ - done_) / rate) : std::string("?")) << "\n";
  std::cerr << line.str();
}

std::string duration_text(double s) {
  const auto total = static_cast<long long>(std::llround(std::max(0.0, s)));
  const long long h = total / 3600, m = total / 60 % 60, sec = total % 60;
  std::ostringstream o;
  if (h > 0) o << h << "h" << std::setw(2) << std::setfill('0') << m << "m";
  else if (m > 0) o << m << "m" << std::setw(2) << std::setfill('0') << sec << "s";
  else o << sec << "s";
  return o.str();
}

}  // namespace mslsim
