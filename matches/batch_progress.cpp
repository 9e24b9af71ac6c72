#include "matches/batch_progress.h"

#include <iomanip>
#include <iostream>

namespace mslsim {

BatchProgressLine::BatchProgressLine(std::string label, std::int64_t total, double interval_s)
    : label_(std::move(label)), total_(total), interval_s_(interval_s), start_(std::chrono::steady_clock::now()),
      last_(start_) {}

void BatchProgressLine::count(std::int64_t done_now) {
  done_ += done_now;
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_).count() < interval_s_ && done_ != total_) return;
  last_ = now;
  const double wall = std::chrono::duration<double>(now - start_).count();
  std::cerr << label_ << ": " << done_ << "/" << total_ << " episodes, " << std::fixed << std::setprecision(1)
            << (wall > 0 ? static_cast<double>(done_) / wall : 0.0) << " /s\n";
}

}  // namespace mslsim
