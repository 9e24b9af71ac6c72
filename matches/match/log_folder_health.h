// A batch's --log-dir (corners, tournament), watched (docs/robustness.md): the first log that
// cannot be written (a full disk, a folder gone) stops logging for the rest of the batch, with one
// named error on standard error at that moment; the episode is played again without its log (play
// is deterministic, so its record is the same) and its partial file removed. The batch goes on, its
// result is written, and the command then fails naming the folder.
#pragma once

#include <atomic>
#include <mutex>
#include <optional>
#include <string>

namespace mslsim {

class LogFolderHealth {
 public:
  explicit LogFolderHealth(std::string dir) : dir_(std::move(dir)) {}
  bool stopped() const { return stopped_.load(std::memory_order_acquire); }
  // Records the first failure and says it on standard error; later ones are dropped. Thread-safe.
  void stop(const std::string& what);
  std::optional<std::string> failure() const;  // "--log-dir 'D': logging stopped: WHAT"

 private:
  std::string dir_;
  std::atomic<bool> stopped_{false};
  mutable std::mutex mutex_;
  std::string first_;
};

}  // namespace mslsim
