// This process's place in an MPI job (docs/design.md §5c). The same `mslsim` binary runs alone or
// as one of the ranks that `mpirun -np N` (or Slurm's `srun`) starts: MPI is initialised only when
// the environment shows such a launcher, so a process started without one runs exactly as it
// would without MPI, with no MPI call, message or cost. The build works without OpenMPI
// (libopenmpi-dev); such a binary refuses to run as one of several ranks.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "matches/batch/rank_link.h"

namespace mslsim {

// What the launcher's environment says: OMPI_COMM_WORLD_SIZE (mpirun), PMIX_RANK or PMI_RANK
// (srun, other launchers) mark a launched process; size and rank where they are given.
struct LauncherView {
  bool launched = false;
  int size = 0;   // 0: not given
  int rank = -1;  // -1: not given
};
using Environment = std::function<const char*(const char*)>;
LauncherView launcher_view(const Environment& env);

// Whether this binary was built with MPI.
bool built_with_mpi();

// One per process, in main(): MPI_Init when the environment shows a launcher, MPI_Finalize (or,
// after a failure, MPI_Abort) at exit.
class MpiSession {
 public:
  MpiSession(int& argc, char**& argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  // Why this process cannot run as the launcher asks (a binary without MPI started as one of
  // several ranks), or nothing.
  const std::optional<std::string>& refusal() const { return refusal_; }
  // The process's exit with `code`. With several ranks a failure (code != 0) aborts the whole job
  // (MPI_Abort: the other ranks may be waiting for this one, and would hang in MPI_Finalize);
  // a success finalizes MPI and returns 0. On a rank other than 0 a failure first waits a few
  // seconds for rank 0 to end the job (it meets the same bad input, and says so once), then
  // prints `held_message` (what this rank would have said) and aborts.
  int exit(int code, const std::string& held_message = {});

 private:
  std::optional<std::string> refusal_;
  bool finalized_ = false;
};

// The job's link between ranks, or nullptr when the process was not started by a launcher.
RankLink* process_rank_link();
int process_rank();   // 0 without MPI
int process_ranks();  // 1 without MPI
// Rank 0, or no MPI: the process that writes results, tables, progress lines and the ledger.
bool is_root();
// "rank 2 (host): " on a rank other than 0, else "": put in front of a rank's own messages.
std::string rank_prefix();

}  // namespace mslsim
