#include "matches/match/log_folder_health.h"

#include <iostream>

namespace mslsim {

void LogFolderHealth::stop(const std::string& what) {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (stopped_.load(std::memory_order_relaxed)) return;
  first_ = "--log-dir '" + dir_ + "': logging stopped at the first failure: " + what;
  stopped_.store(true, std::memory_order_release);
  std::cerr << "mslsim: error: " << first_ << "; the batch goes on without logs\n" << std::flush;
}

std::optional<std::string> LogFolderHealth::failure() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (!stopped_.load(std::memory_order_relaxed)) return std::nullopt;
  return first_;
}

}  // namespace mslsim
