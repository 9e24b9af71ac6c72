// The ledger's cost in `mslsim bench --only matches` (docs/design.md §5b: under 2% of a corner
// batch): real corner records written into a temporary ledger with its episodes table and its
// commit batching, per piece, against the CPU time a corner piece takes on one thread.
#include <unistd.h>

#include <filesystem>

#include "matches/corners/corner_ledger.h"
#include "matches/batch/ledger.h"
#include "tools/bench.h"

namespace mslsim::tools {

nlohmann::json bench_ledger(const nlohmann::json& records, double piece_cpu_s, double min_time_s) {
  namespace fs = std::filesystem;
  const fs::path path =
      fs::temp_directory_path() / ("mslsim-bench-ledger-" + std::to_string(::getpid()) + ".sqlite");
  const auto remove = [&] {
    for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(path.string() + suffix);
  };
  remove();
  std::int64_t pieces = 0;
  double wall = 0.0, cpu = 0.0;
  {
    Ledger ledger =
        Ledger::open(path.string(), {{"command", "bench"}}, false, corner_episode_table());
    const Stopwatch watch;
    do {
      for (const auto& r : records) ledger.record(pieces++, r);
    } while (records.size() > 0 && watch.wall_s() < min_time_s);
    ledger.flush();
    wall = watch.wall_s();
    cpu = watch.cpu_s();
  }
  remove();
  const double per_piece_cpu = pieces ? cpu / static_cast<double>(pieces) : 0.0;
  return {{"ledger_pieces", pieces},
          {"ledger_us_per_piece", pieces ? 1e6 * wall / static_cast<double>(pieces) : 0.0},
          {"ledger_cpu_us_per_piece", 1e6 * per_piece_cpu},
          {"ledger_over_corner_piece", piece_cpu_s > 0 ? per_piece_cpu / piece_cpu_s : 0.0}};
}

}  // namespace mslsim::tools
