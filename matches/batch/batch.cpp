#include "matches/batch/batch.h"

#include <algorithm>
#include <chrono>

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "matches/batch/batch_lanes.h"
#include "matches/batch/batch_ranks.h"
#include "matches/batch/mpi_ranks.h"

namespace mslsim {

using nlohmann::json;

int lane_count(int threads) {
  const auto tbb_threads =
      tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
  return static_cast<int>(
      std::clamp<std::size_t>(static_cast<std::size_t>(std::max(1, threads)), 1, tbb_threads));
}

void play_lanes(int threads, const PlayPiece& play, PieceSource& source) {
  const int lanes = lane_count(threads);
  std::mutex error_mutex;
  std::exception_ptr first_error;
  const auto lane = [&] {
    try {
      while (const std::optional<std::int64_t> i = source.next()) source.deliver(*i, play(*i));
    } catch (...) {
      {
        std::lock_guard lock(error_mutex);
        if (!first_error) first_error = std::current_exception();
      }
      source.fail(std::current_exception());
    }
  };
  tbb::task_arena arena(lanes);
  arena.execute([&] {
    // One task a lane, each taking pieces one by one: pieces differ in length (a saved ball plays
    // on).
    tbb::parallel_for(
        tbb::blocked_range<int>(0, lanes, 1),
        [&](const tbb::blocked_range<int>& r) {
          for (int k = r.begin(); k != r.end(); ++k) lane();
        },
        tbb::simple_partitioner());
  });
  if (first_error) std::rethrow_exception(first_error);
}

PieceDispenser::PieceDispenser(std::int64_t pieces, const std::map<std::int64_t, json>& done,
                               const BatchHooks& hooks, int ranks)
    : hooks_(hooks),
      pieces_(std::max<std::int64_t>(0, pieces)),
      given_done_(static_cast<std::size_t>(pieces_), false),
      records_(hooks.keep_records ? static_cast<std::size_t>(pieces_) : 0),
      have_(static_cast<std::size_t>(pieces_), false),
      rank_pieces_(static_cast<std::size_t>(std::max(1, ranks)), 0) {
  for (auto it = done.lower_bound(0); it != done.end() && it->first < pieces_; ++it) {
    const auto i = static_cast<std::size_t>(it->first);
    given_done_[i] = have_[i] = true;
    if (hooks_.keep_records) records_[i] = it->second;
  }
}

std::int64_t PieceDispenser::first_to_play() {
  while (next_ < pieces_ && given_done_[static_cast<std::size_t>(next_)]) ++next_;
  return next_;
}

std::vector<std::int64_t> PieceDispenser::take(std::int64_t n) {
  std::vector<std::int64_t> out;
  std::lock_guard lock(hand_out_);
  while (static_cast<std::int64_t>(out.size()) < n && first_to_play() < pieces_ && !stopped_ &&
         !failed_) {
    if (hooks_.stop_requested && hooks_.stop_requested()) {
      stopped_ = true;
      break;
    }
    out.push_back(next_++);
  }
  return out;
}

std::optional<std::int64_t> PieceDispenser::next() {
  const std::vector<std::int64_t> one = take(1);
  if (one.empty()) return std::nullopt;
  return one.front();
}

bool PieceDispenser::more() {
  std::lock_guard lock(hand_out_);
  return first_to_play() < pieces_ && !stopped_ && !failed_;
}

void PieceDispenser::deliver(std::int64_t i, json record, int rank) {
  std::lock_guard lock(finished_);
  if (hooks_.finished) hooks_.finished(i, record);
  have_[static_cast<std::size_t>(i)] = true;  // done; its record handed on, held if kept
  if (hooks_.keep_records) records_[static_cast<std::size_t>(i)] = std::move(record);
  ++played_;
  ++rank_pieces_[static_cast<std::size_t>(rank)];
}

void PieceDispenser::fail(std::exception_ptr) {
  std::lock_guard lock(hand_out_);
  failed_ = true;
}

BatchOutcome PieceDispenser::finish() {
  std::lock_guard lock(finished_);
  BatchOutcome out;
  out.records = std::move(records_);
  out.complete = std::all_of(have_.begin(), have_.end(), [](bool h) { return h; });
  out.played = played_;
  out.ranks = static_cast<int>(rank_pieces_.size());
  out.rank_pieces = rank_pieces_;
  return out;
}

json batch_timing(const BatchOutcome& out) {
  json t = {{"ranks", out.ranks}};
  if (out.ranks > 1) {
    t["rank_pieces"] = out.rank_pieces;
    // Per piece another rank played: its report (the record) and rank 0's answer.
    const std::int64_t remote = out.played - out.rank_pieces.front();
    t["traffic_bytes"] = out.traffic_bytes;
    t["traffic_bytes_per_remote_piece"] =
        remote > 0 ? static_cast<double>(out.traffic_bytes) / static_cast<double>(remote) : 0.0;
    t["service_cpu_s"] = out.service_cpu_s;
  }
  return t;
}

BatchOutcome run_batch(std::int64_t pieces, const PlayPiece& play, int threads,
                       const std::map<std::int64_t, json>& done, const BatchHooks& hooks) {
  if (RankLink* link = process_rank_link(); link && link->ranks() > 1)
    return run_batch_ranks(*link, pieces, play, threads, done, hooks);
  const auto start = std::chrono::steady_clock::now();  // timing only
  PieceDispenser dispenser(pieces, done, hooks, 1);
  play_lanes(threads, play, dispenser);
  BatchOutcome out = dispenser.finish();
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace mslsim
