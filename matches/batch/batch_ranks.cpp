#include "matches/batch/batch_ranks.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <ctime>
#include <deque>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include "matches/batch/batch_lanes.h"
#include "matches/batch/batch_progress.h"
#include "matches/config/config.h"
#include "matches/batch/rank_messages.h"

namespace mslsim {

using nlohmann::json;

namespace {

using Clock = std::chrono::steady_clock;

std::string rank_name(int rank, const std::string& host) {
  return "rank " + std::to_string(rank) + " (" + host + ")";
}

std::string seconds_text(double s) {
  std::ostringstream o;
  o << s << " s";
  return o.str();
}

// CPU seconds of the calling thread (timing only: what serving the ranks cost).
double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Sleeps between polls: short right after a message, doubling while nothing arrives.
class PollSleep {
 public:
  PollSleep(double min_s, double max_s) : min_s_(min_s), max_s_(max_s), now_s_(min_s) {}
  void reset() { now_s_ = min_s_; }
  void wait() {
    std::this_thread::sleep_for(std::chrono::duration<double>(now_s_));
    now_s_ = std::min(max_s_, 2.0 * now_s_);
  }

 private:
  double min_s_, max_s_, now_s_;
};

WorkerFailure failure_of(std::exception_ptr e) {
  try {
    std::rethrow_exception(e);
  } catch (const InputError& x) {
    return {x.what(), true};
  } catch (const std::exception& x) {
    return {x.what(), false};
  } catch (...) {
    return {"an exception that is not a std::exception", false};
  }
}

[[noreturn]] void throw_failure(const WorkerFailure& f) {
  if (f.input) throw InputError(f.what);
  throw std::runtime_error(f.what);
}

// ---- rank 0 ----------------------------------------------------------------------------------

// Rank 0's service thread: answers every report of the other ranks until each has said goodbye.
class RootService {
 public:
  RootService(RankLink& link, PieceDispenser& dispenser, std::int64_t pieces,
              const RankTimes& times)
      : link_(link),
        dispenser_(dispenser),
        pieces_(pieces),
        times_(times),
        workers_(static_cast<std::size_t>(link.ranks())) {}

  void run() {
    try {
      serve();
    } catch (...) {
      failure_ = failure_of(std::current_exception());
    }
    if (failure_) {
      dispenser_.fail(nullptr);  // rank 0's own lanes stop too
      tell_all(abandon());
    } else if (lanes_failed_) {
      tell_all(abandon());
    } else {
      RootReply closed;
      closed.more = false;
      closed.closed = true;
      tell_all(closed);
    }
    cpu_s_ = thread_cpu_s();
  }

  // Rank 0's own lanes failed: tell the other ranks and stop serving.
  void lanes_failed() { lanes_failed_ = true; }

  const std::optional<WorkerFailure>& failure() const { return failure_; }
  std::int64_t traffic_bytes() const { return traffic_bytes_; }
  double cpu_s() const { return cpu_s_; }

 private:
  struct Worker {
    std::string host = "?";
    std::set<std::int64_t> outstanding;  // handed to it, no record yet
    bool hello = false, bye = false;
    Clock::time_point heard = Clock::now();
  };

  void serve() {
    int active = link_.ranks() - 1;
    PollSleep sleep(times_.poll_min_s, times_.poll_max_s);
    auto told_waiting = Clock::now();
    while (active > 0 && !failure_ && !lanes_failed_) {
      std::optional<RankDelivery> d = link_.receive(kAnyRank);
      if (!d) {
        check_silence();
        if (seconds_since(told_waiting) >= times_.heartbeat_s) {
          tell_waiting();  // the ranks that said goodbye: rank 0 is alive
          told_waiting = Clock::now();
        }
        sleep.wait();
        continue;
      }
      sleep.reset();
      traffic_bytes_ += static_cast<std::int64_t>(d->bytes.size());
      if (handle(*d)) --active;
    }
  }

  void check_silence() {
    for (std::size_t r = 1; r < workers_.size(); ++r) {
      const Worker& w = workers_[r];
      if (w.bye || seconds_since(w.heard) < times_.silence_s) continue;
      failure_ = WorkerFailure{
          rank_name(static_cast<int>(r), w.host) + " has not been heard from for " +
              seconds_text(times_.silence_s) +
              ": it died or hangs. What finished is kept (the ledger); --resume completes the run",
          false};
      return;
    }
  }

  // One report; true when it was the rank's goodbye.
  bool handle(RankDelivery& d) {
    WorkerReport report = decode_report(d.bytes, d.from);
    Worker& w = workers_.at(static_cast<std::size_t>(d.from));
    w.heard = Clock::now();
    const std::string who = rank_name(d.from, report.hello ? report.hello->host : w.host);
    if (report.hello) {
      w.host = report.hello->host;
      w.hello = true;
      if (report.hello->pieces != pieces_) {
        failure_ = WorkerFailure{who + " has " + std::to_string(report.hello->pieces) +
                                     " pieces to play, rank 0 has " + std::to_string(pieces_) +
                                     ": every rank must run the same command with the same files",
                                 true};
        return false;
      }
    } else if (!w.hello) {
      throw std::runtime_error(who + " reported before saying who it is");
    }
    if (report.failure) {
      failure_ = WorkerFailure{who + ": " + report.failure->what, report.failure->input};
      return false;
    }
    for (auto& [i, record] : report.records) {
      if (w.outstanding.erase(i) == 0)
        throw std::runtime_error(who + " sent the record of piece " + std::to_string(i) +
                                 ", not handed to it");
      dispenser_.deliver(i, std::move(record), d.from);
    }
    RootReply reply;
    if (report.bye) {
      if (!w.outstanding.empty())
        throw std::runtime_error(who + " said goodbye with " +
                                 std::to_string(w.outstanding.size()) + " pieces unfinished");
      w.bye = true;
      reply.more = false;
      send(d.from, reply);
      return true;
    }
    reply.pieces = dispenser_.take(report.want);
    w.outstanding.insert(reply.pieces.begin(), reply.pieces.end());
    reply.more = dispenser_.more();
    send(d.from, reply);
    return false;
  }

  void send(int to, const RootReply& reply) {
    std::string bytes = encode(reply);
    traffic_bytes_ += static_cast<std::int64_t>(bytes.size());
    link_.send(to, std::move(bytes));
  }

  static RootReply abandon() {
    RootReply r;
    r.more = false;
    r.abandon = true;
    return r;
  }

  void tell_waiting() {
    RootReply waiting;
    waiting.more = false;
    for (std::size_t r = 1; r < workers_.size(); ++r)
      if (workers_[r].bye) send(static_cast<int>(r), waiting);
  }

  // Every worker, whether it said goodbye or not.
  void tell_all(const RootReply& reply) {
    for (std::size_t r = 1; r < workers_.size(); ++r) {
      try {
        send(static_cast<int>(r), reply);
      } catch (const std::exception&) {  // the rank may be gone: a failure is reported already
      }
    }
  }

  RankLink& link_;
  PieceDispenser& dispenser_;
  const std::int64_t pieces_;
  const RankTimes times_;
  std::vector<Worker> workers_;
  std::atomic<bool> lanes_failed_{false};
  std::optional<WorkerFailure> failure_;
  std::int64_t traffic_bytes_ = 0;
  double cpu_s_ = 0.0;
};

BatchOutcome run_root(RankLink& link, std::int64_t pieces, const PlayPiece& play, int threads,
                      const std::map<std::int64_t, json>& done, const BatchHooks& hooks,
                      const RankTimes& times) {
  PieceDispenser dispenser(pieces, done, hooks, link.ranks());
  RootService service(link, dispenser, pieces, times);
  std::thread server([&] { service.run(); });
  std::exception_ptr lane_error;
  try {
    play_lanes(threads, play, dispenser);
  } catch (...) {
    lane_error = std::current_exception();
    service.lanes_failed();
  }
  server.join();
  if (lane_error) std::rethrow_exception(lane_error);
  if (service.failure()) throw_failure(*service.failure());
  BatchOutcome out = dispenser.finish();
  out.traffic_bytes = service.traffic_bytes();
  out.service_cpu_s = service.cpu_s();
  return out;
}

// ---- the other ranks -------------------------------------------------------------------------

// A worker rank's pieces: what rank 0 handed it, taken by its lanes; their records wait here
// for the link thread to report them.
class HandedPieces final : public PieceSource {
 public:
  HandedPieces(int lanes, const RankTimes& times) : lanes_(lanes), times_(times) {}

  std::optional<std::int64_t> next() override {
    std::unique_lock lock(m_);
    lanes_cv_.wait(lock, [&] { return !queue_.empty() || !more_ || stopped_; });
    if (stopped_ || queue_.empty()) return std::nullopt;
    const std::int64_t i = queue_.front();
    queue_.pop_front();
    ++running_;
    started_[i] = Clock::now();
    link_cv_.notify_one();
    return i;
  }

  void deliver(std::int64_t i, json record) override {
    std::lock_guard lock(m_);
    if (const auto it = started_.find(i); it != started_.end()) {
      busy_s_ += seconds_since(it->second);
      started_.erase(it);
    }
    ++finished_;
    --running_;
    outbox_.emplace_back(i, std::move(record));
    link_cv_.notify_one();
  }

  void fail(std::exception_ptr error) override {
    std::lock_guard lock(m_);
    if (!failure_) failure_ = failure_of(error);
    stopped_ = true;
    lanes_cv_.notify_all();
    link_cv_.notify_one();
  }

  // Rank 0's answer: pieces to queue, and whether more will come.
  void hand(const RootReply& reply) {
    std::lock_guard lock(m_);
    queue_.insert(queue_.end(), reply.pieces.begin(), reply.pieces.end());
    more_ = more_ && reply.more;
    if (reply.abandon) stopped_ = true;
    lanes_cv_.notify_all();
  }

  // No piece for the lanes any more (the link failed).
  void stop() {
    std::lock_guard lock(m_);
    stopped_ = true;
    lanes_cv_.notify_all();
  }

  // The next report: waits until there are records, room for pieces, the end or a failure to
  // report, or `heartbeat_s` passed (then an empty report, so that rank 0 hears from this rank).
  WorkerReport next_report(double heartbeat_s) {
    std::unique_lock lock(m_);
    const auto ready = [&] { return failure_ || !outbox_.empty() || finished() || want() > 0; };
    link_cv_.wait_for(lock, std::chrono::duration<double>(heartbeat_s), ready);
    WorkerReport r;
    if (failure_) {
      r.failure = failure_;
      return r;
    }
    r.records.assign(std::make_move_iterator(outbox_.begin()),
                     std::make_move_iterator(outbox_.end()));
    outbox_.clear();
    r.bye = finished();
    r.want = want();
    return r;
  }

 private:
  // A piece per lane, and while pieces are short the reserve: the pieces the lanes play in
  // reserve_s at the mean time of those finished (at least one per lane), so no lane waits for rank
  // 0.
  std::int64_t want() const {
    if (!more_ || stopped_) return 0;
    return std::max<std::int64_t>(
        0, lanes_ + reserve() - static_cast<std::int64_t>(queue_.size()) - running_);
  }
  std::int64_t reserve() const {
    if (finished_ == 0) return 0;
    const double mean_s = busy_s_ / static_cast<double>(finished_);
    if (mean_s >= times_.reserve_below_s) return 0;
    const double cap = static_cast<double>(times_.reserve_max_per_lane) * lanes_;
    const double pieces = mean_s > 0.0 ? std::ceil(times_.reserve_s * lanes_ / mean_s) : cap;
    return static_cast<std::int64_t>(std::clamp(pieces, static_cast<double>(lanes_), cap));
  }
  bool finished() const { return !more_ && queue_.empty() && running_ == 0 && outbox_.empty(); }

  const int lanes_;
  const RankTimes times_;
  std::mutex m_;
  std::condition_variable lanes_cv_, link_cv_;
  std::deque<std::int64_t> queue_;
  std::map<std::int64_t, Clock::time_point> started_;
  std::vector<std::pair<std::int64_t, json>> outbox_;
  std::int64_t running_ = 0, finished_ = 0;
  double busy_s_ = 0.0;  // seconds the finished pieces took, for the reserve
  bool more_ = true, stopped_ = false;
  std::optional<WorkerFailure> failure_;
};

// After goodbye: rank 0's word that every rank said goodbye (or that the batch failed), while
// rank 0 keeps saying it is alive. Latency does not matter here: the longer sleep.
std::optional<WorkerFailure> await_closing(RankLink& link, const RankTimes& times) {
  auto heard = Clock::now();
  PollSleep sleep(times.poll_max_s, times.closing_poll_s);
  while (true) {
    if (const std::optional<RankDelivery> d = link.receive(0)) {
      const RootReply r = decode_reply(d->bytes, 0);
      if (r.closed || r.abandon) return std::nullopt;
      heard = Clock::now();
      continue;
    }
    if (seconds_since(heard) > times.silence_s)
      return WorkerFailure{"rank 0 has not closed the batch nor spoken to " +
                               rank_name(link.rank(), link.host()) + " for " +
                               seconds_text(times.silence_s) + ": it died or hangs",
                           false};
    sleep.wait();
  }
}

// A worker rank's link thread: hello, then one report per answer, until goodbye (then the
// closing) or abandon.
// Returns a failure of the link itself (rank 0 silent), if any.
std::optional<WorkerFailure> worker_link(RankLink& link, HandedPieces& handed, std::int64_t pieces,
                                         int lanes, const RankTimes& times) {
  WorkerReport report;
  report.hello = WorkerHello{link.host(), pieces, lanes};
  report.want = lanes;
  while (true) {
    const bool last = report.bye || report.failure;
    link.send(0, encode(report));
    const auto sent = Clock::now();
    PollSleep sleep(times.poll_min_s, times.poll_max_s);
    std::optional<RankDelivery> d;
    while (!(d = link.receive(0))) {
      if (seconds_since(sent) > times.silence_s) {
        handed.stop();
        return WorkerFailure{"rank 0 has not answered " + rank_name(link.rank(), link.host()) +
                                 " for " + seconds_text(times.silence_s) + ": it died or hangs",
                             false};
      }
      sleep.wait();
    }
    const RootReply reply = decode_reply(d->bytes, 0);
    handed.hand(reply);
    if (reply.abandon) return std::nullopt;
    if (last) return await_closing(link, times);
    report = handed.next_report(times.heartbeat_s);
  }
}

BatchOutcome run_worker(RankLink& link, std::int64_t pieces, const PlayPiece& play, int threads,
                        const RankTimes& times) {
  const auto lanes = lane_count(threads);
  HandedPieces handed(lanes, times);
  std::optional<WorkerFailure> link_failure;
  std::thread linker([&] {
    try {
      link_failure = worker_link(link, handed, pieces, lanes, times);
    } catch (...) {
      link_failure = failure_of(std::current_exception());
      handed.stop();
    }
  });
  try {
    play_lanes(threads, play, handed);
  } catch (...) {
    // Reported to rank 0 by the link thread: rank 0 names this rank and fails the batch.
  }
  linker.join();
  if (link_failure) throw_failure(*link_failure);
  BatchOutcome out;
  out.root = false;
  out.complete = false;
  out.ranks = link.ranks();
  return out;
}

}  // namespace

BatchOutcome run_batch_ranks(RankLink& link, std::int64_t pieces, const PlayPiece& play,
                             int threads, const std::map<std::int64_t, json>& done,
                             const BatchHooks& hooks, const RankTimes& times) {
  const auto start = Clock::now();  // timing only
  BatchOutcome out = link.rank() == 0 ? run_root(link, pieces, play, threads, done, hooks, times)
                                      : run_worker(link, pieces, play, threads, times);
  out.wall_s = seconds_since(start);
  return out;
}

}  // namespace mslsim
