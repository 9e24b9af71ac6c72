#include "matches/corners/tune.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

#include <nlopt.h>

#include "matches/batch/batch.h"
#include "matches/batch/batch_progress.h"
#include "matches/batch/ledger.h"
#include "matches/batch/mpi_ranks.h"
#include "matches/corners/corner_batch.h"
#include "matches/config/param_grid.h"
#include "matches/config/team_file.h"
#include "matches/match/match_loop.h"
#include "matches/statistics.h"
#include "matches/version.h"

namespace mslsim {

using nlohmann::json;

namespace {

// DIRECT-L (Gablonsky and Kelley's locally biased DIRECT): bounded, derivative-free and
// deterministic, it samples the centres of ever smaller boxes and needs no smoothness, so a
// piecewise-constant objective (goals of fixed situations) does not stall it (docs/tune.md).
constexpr nlopt_algorithm kAlgorithm = NLOPT_GN_DIRECT_L;

// Ledger pieces: 0 the start on the training seed, 1..M the optimiser's evaluations, then the
// start and the best on the validation seed.
std::int64_t validation_piece(const TuneRequest& r, bool best) {
  return r.evaluations + 1 + (best ? 1 : 0);
}

// Stops the search from inside NLopt's callback, which must not throw through C code.
struct Stopped {};

// One batch played: the judged strategy's goal in each episode, in episode order.
struct Evaluation {
  json record;  // what the ledger keeps (tune_evaluation_table)
  std::vector<bool> goals;
  bool refused() const { return record.contains("refused"); }
  std::int64_t goal_count() const { return std::count(goals.begin(), goals.end(), true); }
};

Evaluation from_record(const json& record) {
  Evaluation e{record, {}};
  for (const auto& g : record["episode_goals"]) e.goals.push_back(g.get<int>() != 0);
  return e;
}

json goals_json(const Evaluation& e) {
  return {{"goals", e.goal_count()}, {"episodes", static_cast<std::int64_t>(e.goals.size())}};
}

// a (a point) against b (the start) on the same episodes: McNemar and Newcombe (statistics.h).
json paired_json(const Evaluation& a, const Evaluation& b) {
  PairedTable t;
  for (std::size_t k = 0; k < a.goals.size() && k < b.goals.size(); ++k)
    t.add(a.goals[k], b.goals[k]);
  const Interval ci = t.difference_ci95();
  return {{"both", t.both},
          {"a_only", t.a_only},
          {"b_only", t.b_only},
          {"neither", t.neither},
          {"mcnemar_p", t.mcnemar_p()},
          {"difference", t.difference()},
          {"difference_ci95", {ci.lo, ci.hi}}};
}

class Tuner {
 public:
  Tuner(const TuneRequest& request, const LedgerOptions* options)
      : req_(request), options_(options) {}

  json run() {
    const auto t0 = std::chrono::steady_clock::now();
    CornerRequest base = req_.base;
    base.progress = false;
    const CornerBatch start_batch(base);  // bad teams or configuration: InputError before anything
    home_ = start_batch.teams().home;
    away_ = start_batch.teams().away;
    config_hash_ = start_batch.config_hash();
    if (options_) {
      ledger_.emplace(Ledger::open(options_->path, tune_identity(req_), options_->resume,
                                   tune_evaluation_table()));
      done_ = ledger_->done();
      if (auto stored = ledger_->result()) return *stored;
    }
    const std::int64_t pieces = req_.evaluations + 1 + (req_.validate_seed ? 2 : 0);
    if (req_.base.progress)
      progress_.emplace("tune", pieces * req_.base.episodes,
                        req_.base.config.number("corner.progress_interval"), "episodes",
                        static_cast<std::int64_t>(done_.size()) * req_.base.episodes,
                        std::to_string(pieces) + " batches x " +
                            std::to_string(req_.base.episodes) + " situations");
    try {
      const json start_params = start_values();
      const Evaluation start = evaluate(0, "train", start_params, req_.base.seed, true);
      if (start.refused())
        throw InputError("tune: the start's configuration is refused: " +
                         start.record["refused"].get<std::string>());
      search();
      json result = build(start, start_params);
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      result["timing"] = {{"wall_s", wall},
                          {"simulated_s", simulated_s_},
                          {"threads", req_.base.threads},
                          {"evaluations_from_ledger", static_cast<std::int64_t>(done_.size())}};
      if (ledger_) ledger_->finish(result);
      return result;
    } catch (const Stopped&) {
      ledger_->flush();
      throw BatchStopped(options_->path, static_cast<std::int64_t>(ledger_->done().size()), pieces,
                         "evaluations");
    }
  }

 private:
  // The resolved value of each key before tuning: the attacking team's for agents.* and
  // home.agents.*, the defending team's for away.agents.*, the world's otherwise.
  json start_values() const {
    json out = json::object();
    for (const auto& p : req_.params) {
      const ScopedKey k = parse_scoped_key(p.key, "--param");
      const Config& c = k.scope == TeamScope::Away ? away_.config : home_.config;
      out[p.key] = c.value(k.key);
    }
    return out;
  }

  bool stop_requested() const {
    return options_ && options_->stop_requested && options_->stop_requested();
  }

  // Piece `piece`: the ledger's record when it holds one, else the batch played with `params`
  // applied (none for the start) on `seed`, recorded.
  Evaluation evaluate(std::int64_t piece, const std::string& kind, const json& params,
                      std::uint64_t seed, bool start) {
    if (const auto it = done_.find(piece); it != done_.end()) {
      if (it->second["params"] !=
          params)  // the identity fixes every input: this is a broken ledger
        throw InputError("ledger '" + options_->path + "': evaluation " + std::to_string(piece) +
                         " holds other parameters than this run makes");
      Evaluation e = from_record(it->second);
      simulated_s_ += e.record.value("simulated_s", 0.0);
      return e;
    }
    if (stop_requested()) throw Stopped{};
    json record = {{"kind", kind}, {"evaluation", piece}, {"seed", seed}, {"params", params}};
    CornerRequest r = req_.base;
    r.seed = seed;
    r.progress = false;
    std::optional<CornerBatch> batch;
    try {
      if (!start) apply_tune_point(r.config, params);
      batch.emplace(r);
      // The cross-key rules of the resolved parameters (thesis (3.3) among them): a batch would
      // play every episode into the same failure.
      resolve_match(r.config, batch->teams().home, batch->teams().away);
    } catch (const InputError& e) {  // a point the configuration refuses (a cross-key rule)
      record["refused"] = e.what();
    }
    std::vector<bool> goals;
    double simulated = 0.0;
    if (batch) {
      BatchHooks hooks;
      hooks.finished = [&](std::int64_t, const json&) {
        if (progress_) progress_->count(1);
      };
      hooks.stop_requested = [&] { return stop_requested(); };
      const BatchOutcome out = run_batch(
          batch->pieces(), [&](std::int64_t i) { return batch->play(i); }, r.threads, {}, hooks);
      if (!out.complete) throw Stopped{};
      for (const auto& e : out.records) {  // one strategy: record i is episode i
        goals.push_back(e["outcome"] == "goal");
        simulated += e["simulated_s"].get<double>();
      }
      record["config_hash"] = batch->config_hash();
    } else if (progress_) {
      progress_->count(r.episodes);
    }
    json bits = json::array();
    for (bool g : goals) bits.push_back(g ? 1 : 0);
    record["goals"] = std::count(goals.begin(), goals.end(), true);
    record["episodes"] = static_cast<std::int64_t>(goals.size());
    record["episode_goals"] = bits;
    record["simulated_s"] = simulated;
    simulated_s_ += simulated;
    if (ledger_) {
      ledger_->record(piece, record);
      ledger_->flush();  // an evaluation is long: a kill loses at most the running one
    }
    return from_record(record);
  }

  static double objective(unsigned n, const double* x, double* /*grad*/, void* data) {
    auto* self = static_cast<Tuner*>(data);
    try {
      return self->evaluate_point(std::vector<double>(x, x + n));
    } catch (...) {
      self->error_ = std::current_exception();
      nlopt_force_stop(self->opt_);
      return 0.0;
    }
  }

  double evaluate_point(const std::vector<double>& x) {
    if (static_cast<int>(evaluations_.size()) >=
        req_.evaluations) {  // the budget, whatever NLopt counts
      nlopt_force_stop(opt_);
      return 0.0;
    }
    const json params = tune_point(req_.params, x);
    const std::int64_t piece = static_cast<std::int64_t>(evaluations_.size()) + 1;
    Evaluation e;
    const auto seen = seen_.find(params.dump());
    if (seen != seen_.end()) {  // an integer key rounded onto a point made before: the same batch
      e = evaluations_[seen->second];
      e.record["evaluation"] = piece;
      e.record["repeat_of"] = seen->second;
      e.record["simulated_s"] = 0.0;
      if (!done_.count(piece) && progress_) progress_->count(req_.base.episodes);
      if (ledger_ && !done_.count(piece)) ledger_->record(piece, e.record);
    } else {
      e = evaluate(piece, "train", params, req_.base.seed, false);
      seen_.emplace(params.dump(), evaluations_.size());
    }
    evaluations_.push_back(e);
    if (req_.base.progress && !done_.count(piece)) report(e);
    // A refused point ranks below every batch (no batch scores fewer than 0 goals).
    return e.refused() ? -1.0 : static_cast<double>(e.goal_count());
  }

  void report(const Evaluation& e) const {
    std::ostringstream o;
    o << "tune: evaluation " << evaluations_.size() - 1 << " (" << evaluations_.size() << " of "
      << req_.evaluations << "): ";
    if (e.refused())
      o << "refused (" << e.record["refused"].get<std::string>() << ")";
    else
      o << "scored " << e.goal_count() << " of " << e.goals.size();
    o << ", " << e.record["params"].dump() << "\n";
    std::cerr << o.str() << std::flush;
  }

  void search() {
    const auto n = static_cast<unsigned>(req_.params.size());
    opt_ = nlopt_create(kAlgorithm, n);
    std::vector<double> lo, hi, x;
    for (const auto& p : req_.params) {
      lo.push_back(p.lo);
      hi.push_back(p.hi);
    }
    const json start = start_values();
    for (std::size_t i = 0; i < req_.params.size(); ++i) {  // DIRECT-L ignores it; kept in the box
      const json& v = start[req_.params[i].key];
      x.push_back(std::clamp(v.is_number() ? v.get<double>() : lo[i], lo[i], hi[i]));
    }
    nlopt_srand(req_.base.seed);  // DIRECT-L draws nothing; a stochastic algorithm would be seeded
    nlopt_set_lower_bounds(opt_, lo.data());
    nlopt_set_upper_bounds(opt_, hi.data());
    nlopt_set_max_objective(opt_, &Tuner::objective, this);
    nlopt_set_maxeval(opt_, req_.evaluations);
    double best = 0.0;
    const nlopt_result r = nlopt_optimize(opt_, x.data(), &best);
    nlopt_destroy(opt_);
    opt_ = nullptr;
    if (error_) std::rethrow_exception(error_);  // Stopped, an InputError, a failure
    stop_reason_ = static_cast<int>(evaluations_.size()) >= req_.evaluations
                       ? "budget"
                       : nlopt_result_to_string(r);
  }

  json build(const Evaluation& start, const json& start_params) {
    json evals = json::array();
    std::optional<std::size_t> best;
    for (std::size_t i = 0; i < evaluations_.size(); ++i) {
      const Evaluation& e = evaluations_[i];
      json row = {{"params", e.record["params"]}};
      if (e.refused())
        row["refused"] = e.record["refused"];
      else
        row["train"] = goals_json(e);
      if (e.record.contains("repeat_of")) row["repeat_of"] = e.record["repeat_of"];
      evals.push_back(row);
      if (!e.refused() && (!best || e.goal_count() > evaluations_[*best].goal_count())) best = i;
    }
    json start_json = {{"params", start_params},
                       {"train", goals_json(start)},
                       {"config_hash", start.record["config_hash"]}};
    json best_json = nullptr;
    if (best) {
      const Evaluation& b = evaluations_[*best];
      json train = goals_json(b);
      train["against_start"] = paired_json(b, start);
      best_json = {{"evaluation", *best},
                   {"params", b.record["params"]},
                   {"train", train},
                   {"config_hash", b.record["config_hash"]}};
      if (req_.validate_seed) {
        const Evaluation vs = evaluate(validation_piece(req_, false), "validation", start_params,
                                       *req_.validate_seed, true);
        const Evaluation vb = evaluate(validation_piece(req_, true), "validation",
                                       b.record["params"], *req_.validate_seed, false);
        start_json["validation"] = goals_json(vs);
        json validation = goals_json(vb);
        validation["against_start"] = paired_json(vb, vs);
        best_json["validation"] = validation;
      }
    }
    json space = json::array();
    for (const auto& p : req_.params)
      space.push_back({{"key", p.key}, {"lo", p.lo}, {"hi", p.hi}, {"integer", p.integer}});
    return {{"schema", "mslsim.tune/1"},
            {"version", std::string(mslsim_version())},
            {"configuration", run_configuration_json(req_.base.config, home_, away_)},
            {"seed", req_.base.seed},
            {"validate_seed", req_.validate_seed ? json(*req_.validate_seed) : json(nullptr)},
            {"episodes", req_.base.episodes},
            {"strategy", std::string(agents::to_string(req_.base.strategies.front()))},
            {"config_hash", config_hash_},
            {"home", req_.base.home},
            {"away", req_.base.away},
            {"teams", teams_json(home_, away_)},
            {"algorithm",
             {{"name", nlopt_algorithm_name(kAlgorithm)},
              {"nlopt", "NLOPT_GN_DIRECT_L"},
              {"budget", req_.evaluations},
              {"stopped_by", stop_reason_}}},
            {"params", space},
            {"start", start_json},
            {"best", best_json},
            {"evaluations", evals}};
  }

  const TuneRequest& req_;
  const LedgerOptions* options_;
  TeamSpec home_, away_;
  std::string config_hash_;
  std::optional<Ledger> ledger_;
  std::map<std::int64_t, json> done_;
  std::optional<BatchProgressLine> progress_;
  std::vector<Evaluation> evaluations_;
  std::map<std::string, std::size_t> seen_;  // a point's params (dump) -> its first evaluation
  nlopt_opt opt_ = nullptr;
  std::exception_ptr error_;
  std::string stop_reason_;
  double simulated_s_ = 0.0;
};

}  // namespace

json run_tune(const TuneRequest& request, const LedgerOptions* ledger) {
  check_tune_space(request.params);
  if (request.evaluations < 1)
    throw InputError("--evaluations must be >= 1, got " + std::to_string(request.evaluations));
  if (request.base.strategies.size() != 1) throw InputError("--strategy: tune judges one strategy");
  if (request.base.episodes < 1) throw InputError("--episodes must be >= 1 for tune");
  if (process_ranks() > 1)
    throw InputError(
        "tune: runs in one process (its evaluations follow one another); start it without mpirun");
  return Tuner(request, ledger).run();
}

namespace {

std::string rate_text(const json& g) {
  std::ostringstream o;
  const double n = g["episodes"].get<double>();
  o << g["goals"].get<std::int64_t>() << " of " << g["episodes"].get<std::int64_t>() << " ("
    << std::fixed << std::setprecision(1) << (n > 0 ? 100.0 * g["goals"].get<double>() / n : 0.0)
    << "%)";
  return o.str();
}

std::string paired_text(const json& p) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(1) << "best only " << p["a_only"].get<std::int64_t>()
    << ", start only " << p["b_only"].get<std::int64_t>() << ", difference "
    << 100.0 * p["difference"].get<double>() << "% ["
    << 100.0 * p["difference_ci95"][0].get<double>() << ", "
    << 100.0 * p["difference_ci95"][1].get<double>()
    << "], exact McNemar p = " << std::setprecision(4) << p["mcnemar_p"].get<double>();
  return o.str();
}

}  // namespace

std::string tune_table(const json& result) {
  std::ostringstream o;
  const json& best = result["best"];
  o << "tune: " << result["strategy"].get<std::string>() << " goals on " << result["episodes"]
    << " paired situations of seed " << result["seed"] << ", " << result["evaluations"].size()
    << " evaluations (" << result["algorithm"]["nlopt"].get<std::string>() << ", stopped by "
    << result["algorithm"]["stopped_by"].get<std::string>() << ")\n";
  o << "  start  " << rate_text(result["start"]["train"]) << "  "
    << result["start"]["params"].dump() << "\n";
  for (std::size_t i = 0; i < result["evaluations"].size(); ++i) {
    const json& e = result["evaluations"][i];
    const bool is_best = !best.is_null() && best["evaluation"].get<std::size_t>() == i;
    o << (is_best ? "* " : "  ") << std::setw(5) << i << "  "
      << (e.contains("refused") ? "refused: " + e["refused"].get<std::string>()
                                : rate_text(e["train"]))
      << "  " << e["params"].dump()
      << (e.contains("repeat_of") ? "  (= " + e["repeat_of"].dump() + ")" : "") << "\n";
  }
  if (best.is_null()) {
    o << "best: none (every point was refused)\n";
    return o.str();
  }
  o << "best: evaluation " << best["evaluation"] << ", " << rate_text(best["train"]) << " vs start "
    << rate_text(result["start"]["train"]) << ": " << paired_text(best["train"]["against_start"])
    << "\n";
  if (best.contains("validation"))
    o << "validation on seed " << result["validate_seed"] << ": best "
      << rate_text(best["validation"]) << ", start " << rate_text(result["start"]["validation"])
      << ": " << paired_text(best["validation"]["against_start"]) << "\n";
  return o.str();
}

json tune_identity(const TuneRequest& r) {
  const TeamSpec home = load_team(r.base.home, r.base.config, TeamScope::Home);
  const TeamSpec away = load_team(r.base.away, r.base.config, TeamScope::Away);
  json space = json::array();
  for (const auto& p : r.params) space.push_back({{"key", p.key}, {"lo", p.lo}, {"hi", p.hi}});
  json id = {{"command", "tune"},
             {"seed", r.base.seed},
             {"validate_seed", r.validate_seed ? json(*r.validate_seed) : json(nullptr)},
             {"episodes", r.base.episodes},
             {"strategy", std::string(agents::to_string(r.base.strategies.front()))},
             {"evaluations", r.evaluations},
             {"algorithm", nlopt_algorithm_name(kAlgorithm)},
             {"params", space},
             {"teams", teams_json(home, away)},
             {"config_hash", run_config_hash(r.base.config, home, away)}};
  id.update(binary_identity());
  return id;
}

LedgerTable tune_evaluation_table() {
  return {"evaluations",
          {{"kind", "TEXT", "/kind"},
           {"evaluation", "INTEGER", "/evaluation"},
           {"seed", "INTEGER", "/seed"},
           {"params", "TEXT", "/params"},
           {"goals", "INTEGER", "/goals"},
           {"episodes", "INTEGER", "/episodes"},
           {"refused", "TEXT", "/refused"}}};
}

}  // namespace mslsim
