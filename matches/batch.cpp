#include "matches/batch.h"

#include <atomic>
#include <chrono>
#include <mutex>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace mslsim {

using nlohmann::json;

BatchOutcome run_batch(std::int64_t pieces, const PlayPiece& play, int threads,
                       const std::map<std::int64_t, json>& done, const BatchHooks& hooks) {
  const auto start = std::chrono::steady_clock::now();  // timing only
  BatchOutcome out;
  out.records.assign(static_cast<std::size_t>(std::max<std::int64_t>(0, pieces)), json());
  std::vector<std::int64_t> todo;
  for (std::int64_t i = 0; i < pieces; ++i) {
    if (const auto it = done.find(i); it != done.end())
      out.records[static_cast<std::size_t>(i)] = it->second;
    else
      todo.push_back(i);
  }
  std::mutex finished_mutex;
  std::atomic<bool> stopped{false};
  std::atomic<std::int64_t> played{0};
  const auto run_one = [&](std::size_t k) {
    if (stopped.load(std::memory_order_relaxed)) return;
    if (hooks.stop_requested && hooks.stop_requested()) {
      stopped = true;
      return;
    }
    const std::int64_t i = todo[k];
    json record = play(i);
    std::lock_guard lock(finished_mutex);
    if (hooks.finished) hooks.finished(i, record);
    out.records[static_cast<std::size_t>(i)] = std::move(record);
    ++played;
  };
  tbb::task_arena arena(std::max(1, threads));
  arena.execute([&] {
    // One piece a task: pieces differ in length (a saved ball plays on), so no chunks.
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, todo.size(), 1), [&](const tbb::blocked_range<std::size_t>& r) {
      for (std::size_t k = r.begin(); k != r.end(); ++k) run_one(k);
    });
  });
  out.played = played;
  out.complete = true;
  for (const auto& r : out.records)
    if (r.is_null()) out.complete = false;
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace mslsim
