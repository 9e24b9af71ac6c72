#include "matches/corners/corner_batch.h"

#include <filesystem>
#include <optional>

#include "matches/batch/batch_ledger.h"
#include "matches/corners/corner_episode_csv.h"
#include "matches/corners/corner_ledger.h"
#include "matches/corners/corner_logs.h"
#include "matches/corners/corner_results.h"
#include "matches/corners/corner_situation.h"
#include "matches/match/log_file.h"
#include "matches/config/team_file.h"
#include "matches/own_code_error.h"
#include "matches/version.h"

namespace mslsim {

using agents::CornerStrategy;
using nlohmann::json;

std::vector<CornerStrategy> all_corner_strategies() {
  return {CornerStrategy::Push, CornerStrategy::Handle, CornerStrategy::Auto};
}

CornerBatch::CornerBatch(const CornerRequest& request) : req_(request) {
  if (req_.episodes < 0) throw InputError("--episodes must be >= 0");
  if (req_.draws < 1) throw InputError("--draws must be >= 1 (the noise draws of every situation)");
  for (auto s : req_.strategies) names_.emplace_back(agents::to_string(s));
  // Validate teams and configuration once, before the batch: bad input is exit 2, not N failures.
  teams_ = load_corner_teams(req_);
  if (req_.log_dir) {
    std::error_code ec;
    std::filesystem::create_directories(*req_.log_dir, ec);
    if (ec)
      throw InputError("--log-dir '" + *req_.log_dir + "': cannot be created (" + ec.message() +
                       ")");
    logs_ = std::make_shared<LogFolderHealth>(*req_.log_dir);
  }
  unlogged_ = req_;
  unlogged_.log_dir.reset();
  for (int k = 0; k < req_.episodes; ++k)  // this shard's episodes: k % N == K - 1
    if (k % req_.shard.count == req_.shard.index - 1) mine_.push_back(k);
}

std::string CornerBatch::config_hash() const {
  return run_config_hash(req_.config, teams_.home, teams_.away);
}

std::int64_t CornerBatch::situations() const { return static_cast<std::int64_t>(mine_.size()); }

std::int64_t CornerBatch::pieces() const {
  return static_cast<std::int64_t>(mine_.size() * static_cast<std::size_t>(req_.draws) *
                                   req_.strategies.size());
}

json CornerBatch::play(std::int64_t piece) const {
  const std::size_t per = req_.strategies.size();
  const auto draws = static_cast<std::size_t>(req_.draws);
  const auto i = static_cast<std::size_t>(piece);
  const int k = mine_[i / (per * draws)];
  const int draw = static_cast<int>(req_.config.integer("corner.noise_draw")) +
                   static_cast<int>((i / per) % draws);
  const CornerStrategy s = req_.strategies[i % per];
  CornerEpisode r;
  try {
    try {
      r = play_corner_episode(logs_ && !logs_->stopped() ? req_ : unlogged_, teams_, k, s, nullptr,
                              draw);
    } catch (const LogWriteError& e) {  // the log folder failed, not the episode: play it unlogged
      logs_->stop(e.what());
      std::error_code ec;
      std::filesystem::remove(
          std::filesystem::path(*req_.log_dir) /
              corner_log_name(k, agents::to_string(s), req_.log_gzip, req_.draws > 1 ? draw : -1),
          ec);
      r = play_corner_episode(unlogged_, teams_, k, s, nullptr, draw);
    }
  } catch (const OwnCodeError&) {
    throw;  // the user's code failed: the batch ends with it
  } catch (const std::exception& e) {
    r = CornerEpisode{};
    r.episode = k;
    r.draw = draw;
    r.strategy = s;
    r.failure = e.what();
    try {
      r.situation = corner_situation_json(corner_situation(req_.config, req_.seed, k));
    } catch (const std::exception&) {  // the failure's reason is already recorded
    }
  }
  return corner_episode_record(r, req_.seed);
}

namespace {

json corners_result(const CornerRequest& req, const CornerTeams& teams,
                    const std::vector<std::string>& names, const std::string& config_hash,
                    json stats, json episodes, double simulated, double n, double wall_s) {
  json out = {{"schema", "mslsim.corners/1"},
              {"version", std::string(mslsim_version())},
              {"configuration", run_configuration_json(req.config, teams.home, teams.away)},
              {"seed", req.seed},
              {"episodes", req.episodes},
              {"draws", req.draws},
              {"config_hash", config_hash},
              {"home", req.home},
              {"away", req.away},
              {"teams", teams_json(teams.home, teams.away)},
              {"strategy_order", names},
              {"shard", {{"index", req.shard.index}, {"count", req.shard.count}}},
              {"strategies", stats["strategies"]},
              {"paired", stats["paired"]},
              {"decide", teams.home.config.text("agents.set_play.corner_decide")},
              {"selection", stats["selection"]},
              {"timing",
               {{"wall_s", wall_s},
                {"simulated_s", simulated},
                {"threads", req.threads},
                {"episodes_per_s", wall_s > 0 ? n / wall_s : 0.0}}}};
  if (!episodes.is_null()) {  // without them (--no-episodes) they are in the ledger or the table
    out["situations"] = stats["situations"];
    out["episode_results"] = std::move(episodes);
  }
  return out;
}

}  // namespace

json CornerBatch::result(const CornerTally& tally, double wall_s) const {
  return corners_result(req_, teams_, names_, config_hash(), tally.statistics(), nullptr,
                        tally.simulated_s(), static_cast<double>(tally.records()), wall_s);
}

json CornerBatch::result(const std::vector<json>& records, double wall_s) const {
  json episodes = json::array();
  double simulated = 0.0;
  for (const auto& r : records) {
    json e = r;
    simulated += e["simulated_s"].get<double>();
    e.erase("simulated_s");  // timing, not a result
    episodes.push_back(std::move(e));
  }
  json stats = corner_statistics(episodes, names_);
  const double n = static_cast<double>(records.size());
  return corners_result(req_, teams_, names_, config_hash(), std::move(stats), std::move(episodes),
                        simulated, n, wall_s);
}

json run_corners(const CornerRequest& req, const LedgerOptions* ledger,
                 std::optional<std::string>* log_failure, CornerCsvStream* table) {
  const CornerBatch batch(req);
  if (!req.episode_results && req.log_dir)
    throw InputError("--no-episodes with --log-dir: the log folder's index lists every episode");
  std::optional<CornerTally> tally;
  if (!req.episode_results) tally.emplace(batch.strategy_names(), req.draws);
  RecordedBatch run{
      batch.pieces(),
      [&](std::int64_t i) { return batch.play(i); },
      req.threads,
      [&](const std::vector<json>& records, const BatchPace& pace) {
        json result =
            tally ? batch.result(*tally, pace.wall_s) : batch.result(records, pace.wall_s);
        try {
          if (!batch.log_failure() && !tally)
            write_corner_log_index(req, result["episode_results"]);
        } catch (const LogWriteError& e) {
          batch.log_failed(e.what());
        }
        // This run's pace: the episodes it played, not those a resumed ledger held.
        result["timing"]["episodes_per_s"] =
            pace.wall_s > 0 ? static_cast<double>(pace.played) / pace.wall_s : 0.0;
        return result;
      },
      req.progress ? "corners" : "",
      req.config.number("corner.progress_interval"),
      "episodes",
      corner_batch_detail(batch.situations(), static_cast<std::int64_t>(req.strategies.size()), 1,
                          req.draws),
      {},
      {}};
  if (tally)
    run.stream = [&](std::int64_t piece, const json& record) {
      tally->add(piece, record);
      if (table) table->add(piece, record);
    };
  json result =
      ledger ? run_recorded_batch(run, ledger, corner_identity(batch), corner_episode_table())
             : run_recorded_batch(run);
  if (table && tally && !result.is_null()) table->commit();
  if (const auto failure = batch.log_failure()) {
    if (!log_failure) throw InputError(*failure);
    *log_failure = failure;
  }
  return result;
}

}  // namespace mslsim
