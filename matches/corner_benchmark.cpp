#include "matches/corner_benchmark.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <numbers>
#include <sstream>

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "matches/batch_ledger.h"
#include "matches/corner_ledger.h"
#include "matches/match_loop.h"
#include "matches/statistics.h"
#include "matches/team_file.h"
#include "referee/rules.h"

namespace mslsim {

using nlohmann::json;
using agents::CornerStrategy;

std::string_view to_string(CornerOutcome o) {
  switch (o) {
    case CornerOutcome::Goal: return "goal";
    case CornerOutcome::Saved: return "saved";
    case CornerOutcome::Blocked: return "blocked";
    case CornerOutcome::Intercepted: return "intercepted";
    case CornerOutcome::Out: return "out";
    case CornerOutcome::Timeout: return "timeout";
    case CornerOutcome::Failed: return "failed";
  }
  return "?";
}

namespace {

// splitmix64: the situation stream of episode k, independent of the strategy.
struct SituationRandom {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0);
  }
};

constexpr std::uint64_t kSituationStream = 0xC0127E5ull;
// Fast positioning ends after this many successive rounds without a move (corner.fast_positioning_settled):
// one calm round may only be the defence not having seen the attack's last move yet.
constexpr int kFastPositioningCalmRounds = 2;

Pose jittered(SituationRandom& r, double x, double y, double theta, double jitter) {
  return {x + r.uniform(-jitter, jitter), y + r.uniform(-jitter, jitter), theta};
}

}  // namespace

CornerSituation corner_situation(const Config& config, std::uint64_t seed, int episode) {
  const FieldGeometry field = *field_preset(config.text("field.preset"));
  SituationRandom r{seed * 0x9E3779B97F4A7C15ull ^ (static_cast<std::uint64_t>(episode) + 1) * 0xD1B54A32D192ED03ull ^
                    kSituationStream};
  CornerSituation s;
  s.episode = episode;
  s.corner_x_sign = (r.next() & 1) ? 1.0 : -1.0;
  double lo = config.number("corner.receiver_dist_min"), hi = config.number("corner.receiver_dist_max");
  if (hi < lo) std::swap(lo, hi);
  s.receiver_dist = r.uniform(lo, hi);
  s.receiver_x = r.uniform(0.0, config.number("corner.receiver_x_max"));
  const double j = config.number("corner.start_jitter");
  const double hl = field.half_length(), hw = field.half_width();
  const double sx = s.corner_x_sign;
  const double up = 0.5 * std::numbers::pi, down = -0.5 * std::numbers::pi;
  // Home attacks +y: keeper in its goal, two defenders back, the taker near the corner, the
  // pusher / receiver and one more attacker before the opponent goal.
  s.home_start[0] = jittered(r, 0.0, -hl + 0.6, up, 0.0);
  s.home_start[1] = jittered(r, -2.0, -2.0, up, j);
  s.home_start[2] = jittered(r, 2.0, -2.0, up, j);
  {
    // The taker behind the ball as seen from the receiver spot (the corner play's line), a
    // little off it: the thesis' shooter waits at the ball, not across the field.
    const Vec2 ball = referee::corner_spot(field, config.number("referee.corner_ball_inset"), Team::Away,
                                           {sx * hw, hl});
    const double spot_x = sx * s.receiver_x, spot_y = hl - s.receiver_dist;
    const double a = std::atan2(ball.y - spot_y, ball.x - spot_x) +
                     r.uniform(-1.0, 1.0) * config.number("corner.taker_start_spread");
    const double d = config.number("corner.taker_start_dist");
    s.home_start[3] = {ball.x + d * std::cos(a), ball.y + d * std::sin(a), a + std::numbers::pi};
  }
  s.home_start[4] = jittered(r, sx * s.receiver_x, hl - s.receiver_dist - 1.0, up, j);
  // Away defends: keeper on its line, four defenders near the penalty area.
  s.away_start[0] = jittered(r, 0.0, hl - 0.6, down, 0.0);
  s.away_start[1] = jittered(r, -1.5, hl - 2.5, down, j);
  s.away_start[2] = jittered(r, 1.5, hl - 2.5, down, j);
  s.away_start[3] = jittered(r, sx * 3.0, hl - 4.0, down, j);
  s.away_start[4] = jittered(r, -sx * 1.0, hl - 5.5, down, j);
  return s;
}

std::vector<CornerStrategy> parse_corner_strategies(const std::vector<std::string>& names) {
  std::vector<CornerStrategy> out;
  for (const auto& s : names) {
    if (s == "push") out.push_back(CornerStrategy::Push);
    else if (s == "handle") out.push_back(CornerStrategy::Handle);
    else if (s == "auto") out.push_back(CornerStrategy::Auto);
    else throw InputError("--strategy: unknown strategy '" + s + "' (expected push, handle, auto)");
    if (std::count(out.begin(), out.end(), out.back()) > 1) throw InputError("--strategy: '" + s + "' given twice");
  }
  return out;
}

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    std::size_t a = 0, b = 0;
    const int k = std::stoi(text.substr(0, slash), &a);
    const int n = std::stoi(text.substr(slash + 1), &b);
    if (a != slash || b != text.size() - slash - 1 || n < 1 || k < 1 || k > n) throw std::invalid_argument("range");
    return {k, n};
  } catch (const std::exception&) {
    throw InputError("--shard '" + text + "': expected K/N with 1 <= K <= N");
  }
}

namespace {

constexpr const char* kReceiverDistKey = "agents.set_play.corner_receiver_dist";
constexpr const char* kReceiverXKey = "agents.set_play.corner_receiver_x";
constexpr const char* kSituationOrigin = "corner situation";

// The episode's match loop. The situation's pusher / receiver spot is the home team's set-play
// spot for this episode: set in the batch's resolved parameters (checked as the configuration
// would check it), or, without those, in a copy of the team's configuration.
std::unique_ptr<MatchLoop> episode_loop(const CornerRequest& req, int episode, const CornerSituation& sit,
                                        const TeamSpec& home_team, const TeamSpec& away,
                                        const ResolvedMatch* resolved) {
  const auto k = static_cast<std::uint64_t>(episode);
  if (resolved) {
    Config::validate(kReceiverDistKey, sit.receiver_dist, kSituationOrigin);
    Config::validate(kReceiverXKey, sit.receiver_x, kSituationOrigin);
    ResolvedMatch r = *resolved;
    r.home.set_play.corner_receiver_dist = sit.receiver_dist;
    r.home.set_play.corner_receiver_x = sit.receiver_x;
    return std::make_unique<MatchLoop>(r, req.seed, k);
  }
  TeamSpec home = home_team;
  home.config.set_value(kReceiverDistKey, sit.receiver_dist, kSituationOrigin);
  home.config.set_value(kReceiverXKey, sit.receiver_x, kSituationOrigin);
  return std::make_unique<MatchLoop>(MatchSpec{req.config, req.seed, k, home, away});
}

// One episode with the two teams already loaded (a batch loads them once, not per episode) and,
// when they could be resolved, their parameters too.
CornerEpisode play_loaded_corner_episode(const CornerRequest& req, int episode, CornerStrategy strategy,
                                         const TeamSpec& home_team, const TeamSpec& away,
                                         const ResolvedMatch* resolved) {
  CornerEpisode result;
  result.episode = episode;
  result.strategy = strategy;
  const CornerSituation sit = corner_situation(req.config, req.seed, episode);
  const std::unique_ptr<MatchLoop> loop_owner = episode_loop(req, episode, sit, home_team, away, resolved);
  MatchLoop& loop = *loop_owner;
  std::unique_ptr<MatchLogWriter> log;
  if (req.log_dir) {
    const auto path = std::filesystem::path(*req.log_dir) /
                      ("corner_" + std::to_string(episode) + "_" + std::string(agents::to_string(strategy)) + ".log");
    log = std::make_unique<MatchLogWriter>(path.string(), req.seed, req.config, loop.world().field());
    loop.attach_log(log.get());
  }
  for (int i = 0; i < kRobotsPerTeam; ++i) {
    loop.world().place_robot(Team::Home, i + 1, sit.home_start[i]);
    loop.world().place_robot(Team::Away, i + 1, sit.away_start[i]);
  }
  // The defence: the keeper and the first corner.defenders field robots (the thesis' own
  // corner experiments, §5.1, had a keeper only).
  const int defenders = req.config.integer("corner.defenders");
  for (int id = 2 + defenders; id <= kRobotsPerTeam; ++id) loop.world().set_robot_active(Team::Away, id, false);
  loop.team(Team::Home).set_corner_strategy(strategy);
  const FieldGeometry& field = loop.world().field();
  const Vec2 ball = referee::corner_spot(field, loop.referee().params().corner_ball_inset, Team::Away,
                                         {sit.corner_x_sign * field.half_width(), field.half_length()});
  const int away_keeper = loop.referee().params().goalkeeper_id;
  const double duration = req.config.number("corner.duration");
  loop.begin_set_piece(RefboxCommandKind::Corner, Team::Home, ball);
  std::optional<double> start;
  const auto watch_start = [&] {
    for (const auto& e : loop.referee_events())
      if (e.kind == referee::RefereeEventKind::Refbox && e.command.kind == RefboxCommandKind::Start && !start)
        start = e.t;
  };
  if (req.config.flag("corner.fast_positioning")) {
    // The teams' walk to their set-play places is the same in every episode and takes seconds
    // of simulation; put them there instead, in rounds (a place depends on the others' places:
    // a receiver looks for a free lane, the defence answers) until no robot has to move.
    // START may come during a round (the robots are placed and still): then no robot is moved
    // any more, the corner is on.
    const int rounds = req.config.integer("corner.fast_positioning_rounds");
    const double look = req.config.number("corner.fast_positioning_look");
    const double settled = req.config.number("corner.fast_positioning_settled");
    const double gap = req.config.number("corner.fast_positioning_gap");
    int calm = 0;
    for (int round = 0; round < rounds && !start; ++round) {
      const double until = loop.time() + look;
      while (loop.time() < until && !start) {
        loop.tick();
        watch_start();
      }
      if (start) break;
      double moved = 0.0;
      for (Team t : {Team::Home, Team::Away})
        for (int id = 1; id <= kRobotsPerTeam; ++id) {
          const engine::RobotState& r = loop.world().robot(t, id);
          if (!r.active) continue;
          const agents::RobotStatus st = loop.team(t).status(id);
          if (!st.role) continue;
          const Pose target{st.target.x, st.target.y, st.target_heading};
          const double distance = std::hypot(target.x - r.x, target.y - r.y);
          moved = std::max(moved, distance);
          // Never onto another robot (overlapping bodies would be thrown apart): it walks.
          if (loop.world().robot_clearance(t, id, target) < gap) continue;
          loop.world().place_robot(t, id, target);
        }
      calm = moved < settled ? calm + 1 : 0;
      if (calm >= kFastPositioningCalmRounds) break;
    }
  }
  std::optional<CornerOutcome> outcome;
  // A generous cap on positioning + play: the referee gives START by its positioning time.
  const double cap = loop.referee().params().positioning_time + loop.referee().params().stop_duration + duration + 5.0;
  while (!outcome && loop.time() < cap) {
    loop.tick();
    watch_start();
    for (const auto& e : loop.referee_events()) {
      if (!start || outcome) continue;
      if (e.kind == referee::RefereeEventKind::Goal) {
        if (e.valid && e.team == Team::Home) {
          outcome = CornerOutcome::Goal;
          result.time_to_goal = e.t - *start;
        } else {
          outcome = CornerOutcome::Out;  // an invalid goal or an own goal ends the attack
        }
      } else if (e.kind == referee::RefereeEventKind::Out) {
        outcome = CornerOutcome::Out;
      } else if (e.kind == referee::RefereeEventKind::Foul) {
        // A foul stops the corner: the attack is over (the defence's foul blocked it).
        outcome = (e.robot && e.robot->team == Team::Away) ? CornerOutcome::Blocked : CornerOutcome::Intercepted;
      }
    }
    if (start && !outcome) {
      for (const auto& e : loop.engine_events()) {
        if (e.kind != engine::EventKind::Touch || e.team != Team::Away) continue;
        if (e.id == away_keeper) outcome = CornerOutcome::Saved;
        else if (e.how == engine::TouchHow::Capture) outcome = CornerOutcome::Intercepted;
        else outcome = CornerOutcome::Blocked;
        break;
      }
      if (!outcome && loop.time() - *start >= duration) outcome = CornerOutcome::Timeout;
    }
  }
  result.outcome = outcome.value_or(CornerOutcome::Timeout);
  if (!start) {
    result.outcome = CornerOutcome::Failed;
    result.failure = "the referee never gave START";
  }
  const auto choice = loop.team(Team::Home).corner_choice();
  result.chosen = choice ? std::string(agents::to_string(*choice)) : "none";
  result.simulated_s = loop.time();
  if (log) log->summary(loop.summary());
  return result;
}

}  // namespace

CornerEpisode play_corner_episode(const CornerRequest& req, int episode, CornerStrategy strategy) {
  return play_loaded_corner_episode(req, episode, strategy, load_team(req.home, req.config),
                                    load_team(req.away, req.config), nullptr);
}

json corner_statistics(const json& episodes, const std::vector<std::string>& strategies) {
  json stats = json::object();
  std::map<std::string, std::map<int, bool>> success;  // strategy -> episode -> goal
  for (const auto& name : strategies) {
    std::int64_t n = 0, goals = 0;
    json outcomes = json::object();
    for (int o = 0; o < kCornerOutcomeCount; ++o) outcomes[std::string(to_string(static_cast<CornerOutcome>(o)))] = 0;
    std::vector<double> times;
    json chosen = json::object();
    for (const auto& e : episodes) {
      if (e["strategy"] != name) continue;
      ++n;
      const std::string outcome = e["outcome"];
      outcomes[outcome] = outcomes[outcome].get<int>() + 1;
      const bool goal = outcome == "goal";
      success[name][e["episode"].get<int>()] = goal;
      if (goal) {
        ++goals;
        times.push_back(e["time_to_goal_s"].get<double>());
      }
      if (name == "auto") {
        const std::string c = e.value("chosen", "none");
        chosen[c] = chosen.value(c, 0) + 1;
      }
    }
    const Interval ci = wilson_interval(goals, n);
    json s = {{"episodes", n},
              {"goals", goals},
              {"success_rate", n ? static_cast<double>(goals) / static_cast<double>(n) : 0.0},
              {"ci95", {ci.lo, ci.hi}},
              {"outcomes", outcomes},
              {"time_to_goal_s", {{"mean", mean(times)}, {"median", median(times)}}}};
    if (name == "auto") s["chosen"] = chosen;
    stats[name] = std::move(s);
  }
  json paired = json::array();
  for (std::size_t i = 0; i < strategies.size(); ++i) {
    for (std::size_t j = i + 1; j < strategies.size(); ++j) {
      std::int64_t both = 0, a_only = 0, b_only = 0, neither = 0;
      for (const auto& [k, a] : success[strategies[i]]) {
        auto it = success[strategies[j]].find(k);
        if (it == success[strategies[j]].end()) continue;
        const bool b = it->second;
        (a && b ? both : a ? a_only : b ? b_only : neither) += 1;
      }
      paired.push_back({{"a", strategies[i]}, {"b", strategies[j]}, {"both", both}, {"a_only", a_only},
                        {"b_only", b_only}, {"neither", neither}, {"mcnemar_p", mcnemar_exact_p(a_only, b_only)}});
    }
  }
  return {{"strategies", stats}, {"paired", paired}};
}

namespace {

json episode_record(const CornerEpisode& r, std::uint64_t seed) {
  json e = {{"episode", r.episode}, {"strategy", std::string(agents::to_string(r.strategy))},
            {"outcome", std::string(to_string(r.outcome))}, {"time_to_goal_s", r.time_to_goal},
            {"chosen", r.chosen}, {"simulated_s", r.simulated_s}};
  if (r.outcome == CornerOutcome::Failed) {
    e["failure"] = r.failure;
    e["seed"] = seed;
  }
  return e;
}

}  // namespace

CornerBatch::CornerBatch(const CornerRequest& request) : req_(request) {
  if (req_.episodes < 0) throw InputError("--episodes must be >= 0");
  for (auto s : req_.strategies) names_.emplace_back(agents::to_string(s));
  // Validate teams and configuration once, before the batch: bad input is exit 2, not N failures.
  home_ = load_team(req_.home, req_.config);
  away_ = load_team(req_.away, req_.config);
  if (req_.log_dir) std::filesystem::create_directories(*req_.log_dir);
  // The engine, referee and agent parameters once for the batch (each episode copies them).
  // Should they not resolve, every episode resolves its own and records why it failed.
  try {
    resolved_ = resolve_match(req_.config, home_, away_);
  } catch (const std::exception&) {
    resolved_.reset();
  }
  for (int k = 0; k < req_.episodes; ++k)  // this shard's episodes: k % N == K - 1
    if (k % req_.shard.count == req_.shard.index - 1) mine_.push_back(k);
}

std::int64_t CornerBatch::pieces() const {
  return static_cast<std::int64_t>(mine_.size() * req_.strategies.size());
}

json CornerBatch::play(std::int64_t piece) const {
  const std::size_t per = req_.strategies.size();
  const auto i = static_cast<std::size_t>(piece);
  const int k = mine_[i / per];
  const CornerStrategy s = req_.strategies[i % per];
  CornerEpisode r;
  try {
    r = play_loaded_corner_episode(req_, k, s, home_, away_, resolved_ ? &*resolved_ : nullptr);
  } catch (const std::exception& e) {
    r = CornerEpisode{k, s, CornerOutcome::Failed, 0.0, "none", e.what(), 0.0};
  }
  return episode_record(r, req_.seed);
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
  return {{"schema", "mslsim.corners/1"},
          {"seed", req_.seed},
          {"episodes", req_.episodes},
          {"config_hash", req_.config.hash()},
          {"home", req_.home},
          {"away", req_.away},
          {"strategy_order", names_},
          {"shard", {{"index", req_.shard.index}, {"count", req_.shard.count}}},
          {"strategies", stats["strategies"]},
          {"paired", stats["paired"]},
          {"episode_results", episodes},
          {"timing", {{"wall_s", wall_s}, {"simulated_s", simulated}, {"threads", req_.threads},
                      {"episodes_per_s", wall_s > 0 ? n / wall_s : 0.0}}}};
}

BatchProgressLine::BatchProgressLine(std::string label, std::int64_t total, double interval_s)
    : label_(std::move(label)), total_(total), interval_s_(interval_s), start_(std::chrono::steady_clock::now()),
      last_(start_) {}

void BatchProgressLine::count(std::int64_t done_now) {
  done_ += done_now;
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_).count() < interval_s_ && done_ != total_) return;
  last_ = now;
  const double wall = std::chrono::duration<double>(now - start_).count();
  std::cerr << label_ << ": " << done_ << "/" << total_ << " episodes, " << std::fixed << std::setprecision(1)
            << (wall > 0 ? static_cast<double>(done_) / wall : 0.0) << " /s\n";
}

json run_corners(const CornerRequest& req, const LedgerOptions* ledger) {
  const CornerBatch batch(req);
  const RecordedBatch run{batch.pieces(), [&](std::int64_t i) { return batch.play(i); }, req.threads,
                          [&](const std::vector<json>& records, double wall_s) { return batch.result(records, wall_s); },
                          req.progress ? "corners" : "", req.config.number("corner.progress_interval"), "episodes"};
  if (!ledger) return run_recorded_batch(run);
  return run_recorded_batch(run, ledger, corner_identity(req), corner_episode_table());
}

json merge_corner_results(const std::vector<json>& shards) {
  if (shards.empty()) throw InputError("merge: no results given");
  const json& first = shards.front();
  for (const auto& s : shards) {
    if (s.value("schema", "") != "mslsim.corners/1") throw InputError("merge: a result is not mslsim.corners/1");
    for (const char* key : {"seed", "episodes", "config_hash", "home", "away", "strategy_order"})
      if (s[key] != first[key])
        throw InputError(std::string("merge: the results differ in \"") + key + "\": not shards of the same work");
    if (s["shard"]["count"] != first["shard"]["count"]) throw InputError("merge: shard counts differ");
  }
  std::vector<json> all;
  std::set<int> indices;
  for (const auto& s : shards) {
    if (!indices.insert(s["shard"]["index"].get<int>()).second)
      throw InputError("merge: shard " + s["shard"]["index"].dump() + " given twice");
    for (const auto& e : s["episode_results"]) all.push_back(e);
  }
  if (static_cast<int>(indices.size()) != first["shard"]["count"].get<int>())
    throw InputError("merge: " + std::to_string(indices.size()) + " of " + first["shard"]["count"].dump() +
                     " shards given");
  // The unsharded order: by episode, then the strategy order.
  const auto order = first["strategy_order"].get<std::vector<std::string>>();
  auto rank = [&](const json& e) {
    const auto it = std::find(order.begin(), order.end(), e["strategy"].get<std::string>());
    return std::pair(e["episode"].get<int>(), it - order.begin());
  };
  std::sort(all.begin(), all.end(), [&](const json& a, const json& b) { return rank(a) < rank(b); });
  json episodes = all;
  json stats = corner_statistics(episodes, order);
  double wall = 0.0, simulated = 0.0;
  for (const auto& s : shards) {
    wall += s["timing"].value("wall_s", 0.0);
    simulated += s["timing"].value("simulated_s", 0.0);
  }
  json out = first;
  out["shard"] = {{"index", 1}, {"count", 1}};
  out["strategies"] = stats["strategies"];
  out["paired"] = stats["paired"];
  out["episode_results"] = episodes;
  out["timing"] = {{"wall_s", wall}, {"simulated_s", simulated}, {"merged_shards", shards.size()}};
  return out;
}

std::string corner_table(const json& result) {
  std::ostringstream o;
  o << std::fixed;
  o << "strategy  episodes  goals  success  95% CI          goal saved blocked intercepted  out timeout failed"
       "  t_goal mean/median\n";
  for (const auto& name : result["strategy_order"]) {
    const json& s = result["strategies"][name.get<std::string>()];
    const json& oc = s["outcomes"];
    o << std::left << std::setw(8) << name.get<std::string>() << std::right << std::setw(10) << s["episodes"].get<int>()
      << std::setw(7) << s["goals"].get<int>() << std::setw(8) << std::setprecision(1)
      << 100.0 * s["success_rate"].get<double>() << "%  [" << std::setprecision(3) << s["ci95"][0].get<double>()
      << ", " << s["ci95"][1].get<double>() << "]" << std::setw(6) << oc["goal"].get<int>() << std::setw(6)
      << oc["saved"].get<int>() << std::setw(8) << oc["blocked"].get<int>() << std::setw(12)
      << oc["intercepted"].get<int>() << std::setw(5) << oc["out"].get<int>() << std::setw(8)
      << oc["timeout"].get<int>() << std::setw(7) << oc["failed"].get<int>() << "   " << std::setprecision(2)
      << s["time_to_goal_s"]["mean"].get<double>() << " / " << s["time_to_goal_s"]["median"].get<double>() << " s\n";
    if (s.contains("chosen")) {
      o << "          auto chose:";
      for (const auto& [k, v] : s["chosen"].items()) o << " " << k << " " << v.get<int>();
      o << "\n";
    }
  }
  for (const auto& p : result["paired"])
    o << "paired " << p["a"].get<std::string>() << " vs " << p["b"].get<std::string>() << ": both "
      << p["both"].get<int>() << ", " << p["a"].get<std::string>() << " only " << p["a_only"].get<int>() << ", "
      << p["b"].get<std::string>() << " only " << p["b_only"].get<int>() << ", neither " << p["neither"].get<int>()
      << ", exact McNemar p = " << std::setprecision(4) << p["mcnemar_p"].get<double>() << "\n";
  return o.str();
}

}  // namespace mslsim
