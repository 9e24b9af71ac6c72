#include "matches/batch/batch_ledger.h"

#include <iostream>

#include "matches/batch/batch_progress.h"
#include "matches/config/team_file.h"
#include "matches/batch/mpi_ranks.h"

namespace mslsim {

using nlohmann::json;

BatchStopped::BatchStopped(const std::string& ledger_path, std::int64_t recorded_pieces,
                           std::int64_t total_pieces, const std::string& unit)
    : std::runtime_error("stopped: " + std::to_string(recorded_pieces) + " of " +
                         std::to_string(total_pieces) + " " + unit +
                         " are recorded in the ledger '" + ledger_path + "'"),
      path(ledger_path),
      recorded(recorded_pieces),
      total(total_pieces) {}

namespace {

// A resume whose plugin teams' libraries differ from those of the ledger's last session says so:
// the pieces it holds were played with the old ones (docs/plugins.md "Plugins and the ledger").
void say_changed_plugins(const Ledger& ledger, const json& plugins, std::size_t done,
                         const std::string& unit) {
  const json before = ledger.last_session_plugins().value_or(json::object());
  for (const auto& [team, digest] : plugins.items()) {
    if (!before.contains(team) || before[team] == digest) continue;
    std::cerr << "mslsim: note: the plugin of team '" << team << "' has changed since the ledger '"
              << ledger.path() << "' was last written (library digest "
              << before[team].get<std::string>() << ", now " << digest.get<std::string>()
              << "): its " << done << " finished " << unit
              << " were played with the old library and are kept; the rest are played with this "
                 "one (the sessions table records both)\n";
  }
}

}  // namespace

json run_recorded_batch(const RecordedBatch& batch, const LedgerOptions* options,
                        const json& identity, const std::optional<LedgerTable>& table) {
  // Under MPI ranks only rank 0 opens the ledger (its `finished` hook sees every rank's
  // records); the other ranks never touch the file, and play what rank 0 hands out.
  const bool root = is_root();
  std::optional<Ledger> ledger;
  std::map<std::int64_t, json> done;
  if (options && root) {
    // The plugins' digests are the session's, not the run's: a fixed plugin resumes the ledger.
    const json plugins = plugin_digests(identity);
    ledger.emplace(
        Ledger::open(options->path, without_plugin_digests(identity), options->resume, table));
    if (batch.stream) {  // streamed: each record handed on (a finished ledger's too), a marker kept
      ledger->each_done([&](std::int64_t piece, const json& record) {
        batch.stream(piece, record);
        done.emplace_hint(done.end(), piece, true);
      });
      if (batch.streamed_from_ledger) batch.streamed_from_ledger();
    } else
      done = ledger->done();
    if (!done.empty()) say_changed_plugins(*ledger, plugins, done.size(), batch.unit);
    ledger->set_session_plugins(plugins);
    if (auto stored = ledger->result()) {  // finished before: nothing to play
      // The other ranks have joined this batch: close it with every piece done.
      if (process_ranks() > 1) run_batch(batch.pieces, batch.play, batch.threads, done);
      return *stored;
    }
  }
  const auto from_ledger = static_cast<std::int64_t>(done.size());
  std::optional<BatchProgressLine> progress;
  if (!batch.progress_label.empty())
    progress.emplace(batch.progress_label, batch.pieces, batch.progress_interval_s, batch.unit,
                     from_ledger, batch.progress_detail);
  BatchHooks hooks;
  hooks.finished = [&](std::int64_t piece, const json& record) {
    if (ledger) ledger->record(piece, record);
    if (batch.stream) batch.stream(piece, record);
    if (progress) progress->count(1);
  };
  hooks.keep_records = !batch.stream;
  if (ledger && options->stop_requested) hooks.stop_requested = options->stop_requested;
  const BatchOutcome out = run_batch(batch.pieces, batch.play, batch.threads, done, hooks);
  if (!out.root) return json();  // another MPI rank: rank 0 has the records
  if (!out.complete) {
    if (!ledger) throw std::logic_error("run_recorded_batch: a batch without a ledger was stopped");
    ledger->flush();
    throw BatchStopped(options->path, from_ledger + out.played, batch.pieces, batch.unit);
  }
  BatchPace pace{out.wall_s, out.played, {}};
  for (const auto& [piece, record] : done) pace.from_ledger.insert(piece);
  json result = batch.result(batch.stream ? std::vector<json>() : out.records, pace);
  result["timing"].update(batch_timing(out));
  if (ledger) {
    result["timing"]["pieces_from_ledger"] = from_ledger;
    ledger->finish(result);
  }
  return result;
}

}  // namespace mslsim
