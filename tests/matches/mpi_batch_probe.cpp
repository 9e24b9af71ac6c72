// A batch of toy pieces (tests/matches/toy_pieces.h) run as `mslsim` runs one, for the MPI fault
// tests (tests/tools/test_mpi_cli.cpp): started alone or by mpirun, rank 0 appends each finished
// record to a file as it arrives, flushed (what the ledger does), and a resumed run reads that
// file back as the pieces done. A test can make one rank die (SIGKILL) after it played K
// pieces, or throw. Rank 0 stops handing out pieces on SIGTERM or SIGINT, as the commands will.
//
//   mpi_batch_probe --pieces N [--threads T] [--piece-ms MS] [--records F] [--resume]
//                   [--die-rank R --die-after K] [--throw-rank R] [--json F]
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <stdexcept>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "matches/batch/batch.h"
#include "matches/batch/mpi_ranks.h"
#include "tests/matches/toy_pieces.h"

namespace {

using nlohmann::json;

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

struct Options {
  std::int64_t pieces = 0;
  int threads = 1;
  int piece_ms = 20;
  std::string records, json_out;
  bool resume = false;
  int die_rank = -1, die_after = 0, throw_rank = -1;
};

Options parse(int argc, char** argv) {
  Options o;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    const auto value = [&] {
      if (k + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      return std::string(argv[++k]);
    };
    if (a == "--pieces")
      o.pieces = std::stoll(value());
    else if (a == "--threads")
      o.threads = std::stoi(value());
    else if (a == "--piece-ms")
      o.piece_ms = std::stoi(value());
    else if (a == "--records")
      o.records = value();
    else if (a == "--json")
      o.json_out = value();
    else if (a == "--resume")
      o.resume = true;
    else if (a == "--die-rank")
      o.die_rank = std::stoi(value());
    else if (a == "--die-after")
      o.die_after = std::stoi(value());
    else if (a == "--throw-rank")
      o.throw_rank = std::stoi(value());
    else
      throw std::invalid_argument("unknown argument " + a);
  }
  return o;
}

// The records file as pieces done; a last line cut short by a kill is not a record.
std::map<std::int64_t, json> read_done(const std::string& path) {
  std::map<std::int64_t, json> done;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    const json j = json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.is_array() || j.size() != 2) continue;
    done[j[0].get<std::int64_t>()] = j[1];
  }
  return done;
}

int run(const Options& o) {
  const int rank = mslsim::process_rank();
  std::atomic<int> played_here{0};
  const mslsim::PlayPiece play = [&](std::int64_t i) {
    if (rank == o.throw_rank)
      throw std::runtime_error("piece " + std::to_string(i) + " broke on purpose");
    std::this_thread::sleep_for(std::chrono::milliseconds(o.piece_ms) +
                                mslsim::testing::toy_duration(i));
    if (rank == o.die_rank && ++played_here > o.die_after) std::raise(SIGKILL);
    return mslsim::testing::toy_record(i);
  };
  std::map<std::int64_t, json> done;
  std::ofstream records;
  mslsim::BatchHooks hooks;
  if (mslsim::is_root()) {
    if (o.resume && !o.records.empty()) done = read_done(o.records);
    if (!o.records.empty()) {
      records.open(o.records, o.resume ? std::ios::app : std::ios::trunc);
      hooks.finished = [&](std::int64_t i, const json& record) {
        records << json::array({i, record}).dump() << "\n" << std::flush;
      };
    }
    std::signal(SIGTERM, on_signal);
    std::signal(SIGINT, on_signal);
    hooks.stop_requested = [] { return g_stop != 0; };
  }
  const mslsim::BatchOutcome out = mslsim::run_batch(o.pieces, play, o.threads, done, hooks);
  if (!out.root) return 0;
  if (!o.json_out.empty())
    std::ofstream(o.json_out) << json{{"records", out.records},
                                      {"complete", out.complete},
                                      {"played", out.played},
                                      {"timing", mslsim::batch_timing(out)}}
                                     .dump()
                              << "\n";
  return out.complete ? 0 : 3;
}

}  // namespace

int main(int argc, char** argv) {
  mslsim::MpiSession session(argc, argv);
  int code = 0;
  std::string message;
  try {
    code = run(parse(argc, argv));
  } catch (const std::exception& e) {
    message = "mpi_batch_probe: error: " + mslsim::rank_prefix() + e.what() + "\n";
    code = 1;
  }
  if (mslsim::is_root()) {
    std::cerr << message;
    message.clear();
  }
  return session.exit(code, message);
}
