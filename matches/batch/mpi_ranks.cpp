#include "matches/batch/mpi_ranks.h"

#include <charconv>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <list>
#include <memory>
#include <stdexcept>
#include <string_view>
#include <thread>
#include <utility>

#if MSLSIM_HAVE_MPI
#include <mpi.h>
#endif

namespace mslsim {

namespace {

std::optional<int> whole(const char* text) {
  if (!text) return std::nullopt;
  const std::string_view s(text);
  int v = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

const char* system_env(const char* name) { return std::getenv(name); }

}  // namespace

LauncherView launcher_view(const Environment& env) {
  LauncherView v;
  for (const char* key : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK"})
    v.launched = v.launched || env(key);
  if (!v.launched) return v;
  for (const char* key : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "SLURM_NTASKS"})
    if (const auto n = whole(env(key)); n && v.size == 0) v.size = *n;
  for (const char* key : {"OMPI_COMM_WORLD_RANK", "PMIX_RANK", "PMI_RANK"})
    if (const auto r = whole(env(key)); r && v.rank < 0) v.rank = *r;
  return v;
}

#if MSLSIM_HAVE_MPI

namespace {

constexpr int kBatchTag = 18;
// How long a failing rank other than 0 waits for rank 0 to end the job before it does.
constexpr std::chrono::seconds kRootFailureGrace{3};

void check(int rc, const char* what) {
  if (rc != MPI_SUCCESS) throw std::runtime_error(std::string("MPI: ") + what + " failed");
}

// The job's ranks over MPI: non-blocking sends (each buffer kept until MPI is done with it) and
// probes; one thread at a time (MPI_THREAD_SERIALIZED).
class MpiLink final : public RankLink {
 public:
  MpiLink() {
    check(MPI_Comm_dup(MPI_COMM_WORLD, &comm_), "MPI_Comm_dup");
    check(MPI_Comm_rank(comm_, &rank_), "MPI_Comm_rank");
    check(MPI_Comm_size(comm_, &ranks_), "MPI_Comm_size");
    char name[MPI_MAX_PROCESSOR_NAME] = {};
    int length = 0;
    check(MPI_Get_processor_name(name, &length), "MPI_Get_processor_name");
    host_.assign(name, static_cast<std::size_t>(length));
  }
  int rank() const override { return rank_; }
  int ranks() const override { return ranks_; }
  std::string host() const override { return host_; }

  void send(int to, std::string bytes) override {
    pending_.emplace_back();
    Pending& p = pending_.back();
    p.bytes = std::move(bytes);
    check(MPI_Isend(p.bytes.data(), static_cast<int>(p.bytes.size()), MPI_BYTE, to, kBatchTag,
                    comm_, &p.request),
          "MPI_Isend");
    progress();
  }

  std::optional<RankDelivery> receive(int from) override {
    progress();
    int flag = 0;
    MPI_Message message;
    MPI_Status status;
    check(MPI_Improbe(from == kAnyRank ? MPI_ANY_SOURCE : from, kBatchTag, comm_, &flag, &message,
                      &status),
          "MPI_Improbe");
    if (!flag) return std::nullopt;
    int count = 0;
    check(MPI_Get_count(&status, MPI_BYTE, &count), "MPI_Get_count");
    RankDelivery d{status.MPI_SOURCE, std::string(static_cast<std::size_t>(count), '\0')};
    check(MPI_Mrecv(d.bytes.data(), count, MPI_BYTE, &message, MPI_STATUS_IGNORE), "MPI_Mrecv");
    return d;
  }

  // Before MPI_Finalize: every send delivered (sleeping between tests, never spinning).
  void drain() {
    while (!pending_.empty()) {
      progress();
      if (!pending_.empty()) std::this_thread::sleep_for(std::chrono::microseconds(100));
    }
  }

 private:
  struct Pending {
    MPI_Request request = MPI_REQUEST_NULL;
    std::string bytes;
  };
  void progress() {
    for (auto it = pending_.begin(); it != pending_.end();) {
      int done = 0;
      check(MPI_Test(&it->request, &done, MPI_STATUS_IGNORE), "MPI_Test");
      it = done ? pending_.erase(it) : std::next(it);
    }
  }

  MPI_Comm comm_ = MPI_COMM_NULL;
  int rank_ = 0, ranks_ = 1;
  std::string host_;
  std::list<Pending> pending_;  // a list: a buffer never moves while MPI holds it
};

std::unique_ptr<MpiLink> g_link;  // the process's, set by MpiSession

}  // namespace

bool built_with_mpi() { return true; }

MpiSession::MpiSession(int& argc, char**& argv) {
  if (!launcher_view(system_env).launched) return;
  int provided = 0;
  // Serialized: during a batch only its service or link thread calls MPI.
  MPI_Init_thread(&argc, &argv, MPI_THREAD_SERIALIZED, &provided);
  if (provided < MPI_THREAD_SERIALIZED) {
    refusal_ =
        "this MPI library does not allow calls from more than one thread (MPI_THREAD_SERIALIZED)";
    return;
  }
  g_link = std::make_unique<MpiLink>();
}

MpiSession::~MpiSession() { exit(0); }

int MpiSession::exit(int code, const std::string& held_message) {
  if (finalized_ || !g_link) {
    std::cerr << held_message;
    return code;
  }
  finalized_ = true;
  if (code != 0 && g_link->ranks() > 1) {
    if (g_link->rank() != 0) {
      std::this_thread::sleep_for(kRootFailureGrace);
      std::cerr << held_message << std::flush;
    }
    MPI_Abort(MPI_COMM_WORLD, code);
  }
  g_link->drain();
  g_link.reset();
  MPI_Finalize();
  return code;
}

RankLink* process_rank_link() { return g_link.get(); }

#else  // built without MPI

bool built_with_mpi() { return false; }

MpiSession::MpiSession(int&, char**&) {
  const LauncherView v = launcher_view(system_env);
  if (v.launched && (v.size > 1 || v.rank > 0))
    refusal_ =
        "started by an MPI launcher as one of several ranks, but this mslsim was built without MPI "
        "(install openmpi-bin and libopenmpi-dev and rebuild); run it without mpirun, or share the "
        "work with --shard K/N";
}

MpiSession::~MpiSession() = default;

int MpiSession::exit(int code, const std::string& held_message) {
  std::cerr << held_message;
  return code;
}

RankLink* process_rank_link() { return nullptr; }

#endif

int process_rank() { return process_rank_link() ? process_rank_link()->rank() : 0; }
int process_ranks() { return process_rank_link() ? process_rank_link()->ranks() : 1; }
bool is_root() { return process_rank() == 0; }

std::string rank_prefix() {
  const RankLink* link = process_rank_link();
  if (!link || link->rank() == 0) return "";
  return "rank " + std::to_string(link->rank()) + " (" + link->host() + "): ";
}

}  // namespace mslsim
