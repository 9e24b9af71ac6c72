#include "matches/match_loop.h"

#include <cmath>

#include "engine/seed_mix.h"
#include "matches/agent_params.h"
#include "matches/engine_params.h"
#include "matches/referee_params.h"

namespace mslsim {

using nlohmann::json;

namespace {

std::string_view line_name(engine::Line l) { return l == engine::Line::Touch ? "touch" : "goal"; }

json team_or_null(const std::optional<Team>& t) { return t ? json(std::string(to_string(*t))) : json(nullptr); }

json robot_ref_json(const std::optional<referee::RobotRef>& r) {
  if (!r) return nullptr;
  return {{"team", std::string(to_string(r->team))}, {"id", r->id}};
}

// Different streams for the two teams' agents and the engine, from the one master seed
// (engine/seed_mix.h).
std::uint64_t mix(std::uint64_t seed, std::uint64_t episode, std::uint64_t stream) {
  return mix64(seed * kGoldenGamma ^ (episode + 0x632BE59BD9B4E019ull) * 0xBF58476D1CE4E5B9ull ^
               (stream + 1) * 0x94D049BB133111EBull);
}

constexpr std::uint64_t kHomeAgentStream = 101;
constexpr std::uint64_t kAwayAgentStream = 102;

}  // namespace

std::string_view to_string(TickPhase phase) {
  switch (phase) {
    case TickPhase::Observation: return "observation";
    case TickPhase::AgentsHome: return "agents_home";
    case TickPhase::AgentsAway: return "agents_away";
    case TickPhase::EngineStep: return "engine_step";
    case TickPhase::Referee: return "referee";
    case TickPhase::Logging: return "logging";
  }
  return "?";
}

json ball_json(const engine::BallState& b) {
  return {{"x", b.x}, {"y", b.y}, {"z", b.z}, {"vx", b.vx}, {"vy", b.vy}, {"vz", b.vz}};
}

json robot_json(const engine::RobotState& r, const agents::RobotStatus* status) {
  json j = {{"team", std::string(to_string(r.team))},
            {"id", r.id},
            {"x", r.x},
            {"y", r.y},
            {"theta", r.theta},
            {"vx", r.vx},
            {"vy", r.vy},
            {"omega", r.omega},
            {"has_ball", r.has_ball}};
  j["role"] = status ? std::string(agents::role_name(*status)) : std::string();
  j["action"] = status ? std::string(agents::to_string(status->action)) : std::string();
  return j;
}

json referee_event_json(const referee::RefereeEvent& e) {
  using referee::RefereeEventKind;
  json j = {{"t", e.t}, {"kind", std::string(to_string(e.kind))}};
  switch (e.kind) {
    case RefereeEventKind::Refbox: {
      j["command"] = std::string(to_string(e.command.kind));
      j["team"] = team_or_null(e.command.team);
      j["ball"] = ball_json(e.ball);
      json robots = json::array();
      for (const auto& r : e.robots)
        if (r.active) robots.push_back(robot_json(r, nullptr));
      for (auto& r : robots) {  // a snapshot of positions: roles belong to frames
        r.erase("role");
        r.erase("action");
      }
      j["robots"] = std::move(robots);
      if (e.places_ball) j["placed"] = {{"x", e.command.ball.x}, {"y", e.command.ball.y}};
      break;
    }
    case RefereeEventKind::Out:
      j["line"] = std::string(line_name(e.line));
      j["x"] = e.x;
      j["y"] = e.y;
      j["last_touch"] = robot_ref_json(e.robot);
      break;
    case RefereeEventKind::Goal:
      j["team"] = team_or_null(e.team);
      j["scorer"] = robot_ref_json(e.robot);
      j["valid"] = e.valid;
      if (!e.valid) j["reason"] = std::string(to_string(e.reason));
      j["x"] = e.x;
      j["y"] = e.y;
      break;
    case RefereeEventKind::Foul:
      j["team"] = team_or_null(e.robot ? std::optional<Team>(e.robot->team) : e.team);
      j["id"] = e.robot ? json(e.robot->id) : json(nullptr);
      j["rule"] = std::string(to_string(e.rule));
      j["x"] = e.x;
      j["y"] = e.y;
      break;
    case RefereeEventKind::SetPieceTaken:
      j["team"] = team_or_null(e.team);
      j["id"] = e.robot ? json(e.robot->id) : json(nullptr);
      j["by_timeout"] = e.by_timeout;
      break;
    case RefereeEventKind::TooClose:
      j["team"] = team_or_null(e.team);
      j["ids"] = e.ids;
      break;
  }
  return j;
}

json touch_event_json(const engine::Event& e) {
  return {{"t", e.t},
          {"kind", "touch"},
          {"team", std::string(to_string(e.team))},
          {"id", e.id},
          {"how", std::string(engine::to_string(e.how))},
          {"x", e.x},
          {"y", e.y}};
}

json decision_event_json(Team team, const agents::DecisionEvent& e) {
  json j = {{"t", e.t},
            {"kind", e.kind == agents::DecisionEvent::Kind::Role ? "role" : "action"},
            {"team", std::string(to_string(team))},
            {"id", e.id},
            {"from", std::string(e.from)},
            {"to", std::string(e.to)}};
  if (e.has_rankings) {
    json rankings = json::object(), weighted = json::object();
    for (int s = 0; s < agents::kSkillCount; ++s) {
      const auto name = std::string(agents::to_string(static_cast<agents::Skill>(s)));
      rankings[name] = e.rankings[static_cast<std::size_t>(s)];
      weighted[name] = e.weighted[static_cast<std::size_t>(s)];
    }
    j["rankings"] = std::move(rankings);
    j["weighted"] = std::move(weighted);
  }
  return j;
}

ResolvedMatch resolve_match(const Config& config, const TeamSpec& home, const TeamSpec& away) {
  return {engine_params(config), referee_params(config), agent_params(home.config), agent_params(away.config),
          config.number("log.rate_hz")};
}

struct MatchLoop::Impl {
  Impl(const MatchSpec& spec) : Impl(resolve_match(spec.config, spec.home, spec.away), spec.seed, spec.episode) {}
  Impl(const ResolvedMatch& r, std::uint64_t seed, std::uint64_t episode)
      : physics(r.physics),
        world(physics, seed, episode),
        referee(r.referee, physics),
        home(Team::Home, r.home, physics.field, mix(seed, episode, kHomeAgentStream)),
        away(Team::Away, r.away, physics.field, mix(seed, episode, kAwayAgentStream)),
        log_period(1.0 / r.log_rate_hz) {}

  agents::TeamAgent& team(Team t) { return t == Team::Home ? home : away; }

  Observation frame;  // the frame being delivered (its storage swapped with the engine's)

  void deliver(std::span<const referee::RefereeEvent> events) {
    referee_events.assign(events.begin(), events.end());
    for (const auto& e : referee_events) {
      if (e.kind != referee::RefereeEventKind::Refbox) continue;
      home.on_refbox(e.command);
      away.on_refbox(e.command);
    }
  }

  void log_events(std::span<const agents::DecisionEvent> home_decisions,
                  std::span<const agents::DecisionEvent> away_decisions) {
    if (!log) return;
    for (const auto& d : home_decisions) log->event(decision_event_json(Team::Home, d));
    for (const auto& d : away_decisions) log->event(decision_event_json(Team::Away, d));
    for (const auto& e : world.events())
      if (e.kind == engine::EventKind::Touch) log->event(touch_event_json(e));
    for (const auto& e : referee_events) log->event(referee_event_json(e));
  }

  void log_frame_if_due() {
    if (!log) return;
    const double t = world.time();
    if (t + 1e-9 < next_frame) return;
    next_frame += log_period;
    while (next_frame <= t) next_frame += log_period;
    const auto& s = world.state();
    json robots = json::array();
    for (const auto& r : s.robots) {
      if (!r.active) continue;
      const agents::RobotStatus status = team(r.team).status(r.id);
      robots.push_back(robot_json(r, &status));
    }
    log->frame({{"t", t},
                {"play_mode", std::string(to_string(referee.play_mode()))},
                {"ball", ball_json(s.ball)},
                {"robots", std::move(robots)}});
  }

  engine::EngineParams physics;
  engine::World world;
  referee::Referee referee;
  agents::TeamAgent home;
  agents::TeamAgent away;
  double log_period;
  double next_frame = 0.0;
  MatchLogWriter* log = nullptr;
  TickObserver* observer = nullptr;
  std::vector<referee::RefereeEvent> referee_events;

  void phase_ends(TickPhase p) {
    if (observer) observer->phase_ends(p);
  }
};

MatchLoop::MatchLoop(const MatchSpec& spec) : impl_(std::make_unique<Impl>(spec)) {}
MatchLoop::MatchLoop(const ResolvedMatch& params, std::uint64_t seed, std::uint64_t episode)
    : impl_(std::make_unique<Impl>(params, seed, episode)) {}
MatchLoop::~MatchLoop() = default;

void MatchLoop::attach_log(MatchLogWriter* log) {
  impl_->log = log;
  impl_->next_frame = impl_->world.time();
}

void MatchLoop::set_tick_observer(TickObserver* observer) { impl_->observer = observer; }

void MatchLoop::begin_match() {
  impl_->deliver(impl_->referee.begin_match(impl_->world));
  impl_->log_events({}, {});
  impl_->log_frame_if_due();
}

void MatchLoop::begin_set_piece(RefboxCommandKind kind, std::optional<Team> team, Vec2 ball) {
  impl_->deliver(impl_->referee.begin_set_piece(impl_->world, kind, team, ball));
  impl_->log_events({}, {});
  impl_->log_frame_if_due();
}

void MatchLoop::tick() {
  Impl& m = *impl_;
  if (m.observer) m.observer->tick_begins();
  // Perception: each robot's vision frame, when one is due (68 Hz, with latency).
  for (Team t : {Team::Home, Team::Away})
    for (int id = 1; id <= kRobotsPerTeam; ++id)
      if (m.world.robot(t, id).active)
        if (m.world.observe(t, id, m.frame)) m.team(t).on_observation(m.frame);
  m.phase_ends(TickPhase::Observation);
  // Decisions and drive commands.
  const double now = m.world.time();
  const auto home_cmds = m.home.tick(now);
  m.phase_ends(TickPhase::AgentsHome);
  const auto away_cmds = m.away.tick(now);
  m.phase_ends(TickPhase::AgentsAway);
  for (int id = 1; id <= kRobotsPerTeam; ++id) {
    m.world.command(Team::Home, id, home_cmds[static_cast<std::size_t>(id - 1)]);
    m.world.command(Team::Away, id, away_cmds[static_cast<std::size_t>(id - 1)]);
  }
  // Physics, then the referee judges the new truth; its commands reach the agents next tick.
  m.world.step();
  m.phase_ends(TickPhase::EngineStep);
  m.deliver(m.referee.update(m.world));
  m.phase_ends(TickPhase::Referee);
  m.log_events(m.home.decisions(), m.away.decisions());
  m.log_frame_if_due();
  m.phase_ends(TickPhase::Logging);
}

double MatchLoop::time() const { return impl_->world.time(); }
engine::World& MatchLoop::world() { return impl_->world; }
const engine::World& MatchLoop::world() const { return impl_->world; }
const referee::Referee& MatchLoop::referee() const { return impl_->referee; }
agents::TeamAgent& MatchLoop::team(Team t) { return impl_->team(t); }
const agents::TeamAgent& MatchLoop::team(Team t) const { return t == Team::Home ? impl_->home : impl_->away; }
std::span<const referee::RefereeEvent> MatchLoop::referee_events() const { return impl_->referee_events; }
std::span<const engine::Event> MatchLoop::engine_events() const { return impl_->world.events(); }

json MatchLoop::summary() const {
  const auto score = impl_->referee.score();
  return {{"score", {{"home", score.home}, {"away", score.away}}},
          {"duration_s", impl_->world.time()},
          {"play_mode", std::string(to_string(impl_->referee.play_mode()))}};
}

}  // namespace mslsim
