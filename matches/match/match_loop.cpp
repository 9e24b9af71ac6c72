#include "matches/match/match_loop.h"

#include <cmath>

#include "messages/seed_mix.h"
#include "matches/config/agent_params.h"
#include "matches/config/engine_params.h"
#include "matches/config/referee_params.h"
#include "matches/plugin/plugin_team.h"

namespace mslsim {

using nlohmann::json;

namespace {

// Different streams for the two teams' agents and the engine, from the one master seed
// (messages/seed_mix.h).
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

ResolvedMatch resolve_match(const Config& config, const TeamSpec& home, const TeamSpec& away) {
  return {engine_params(config),
          referee_params(config),
          agent_params(home.config),
          agent_params(away.config),
          config.number("log.rate_hz"),
          home.plugin,
          away.plugin,
          home.name,
          away.name};
}

struct MatchLoop::Impl {
  Impl(const MatchSpec& spec)
      : Impl(resolve_match(spec.config, spec.home, spec.away), spec.seed, spec.episode) {}
  Impl(const ResolvedMatch& r, std::uint64_t seed, std::uint64_t episode)
      : physics(r.physics),
        world(physics, seed, episode),
        referee(r.referee, physics),
        home(Team::Home, r.home, physics.field, mix(seed, episode, kHomeAgentStream)),
        away(Team::Away, r.away, physics.field, mix(seed, episode, kAwayAgentStream)),
        log_period(1.0 / r.log_rate_hz) {
    attach_plugin(Team::Home, r.home_plugin, r.home_name, r.home, seed, episode);
    attach_plugin(Team::Away, r.away_plugin, r.away_name, r.away, seed, episode);
  }

  // A plugin team (docs/plugins.md) drives its team or chooses its corner plays, as it says.
  void attach_plugin(Team t, const std::string& path, const std::string& name,
                     const agents::AgentParams& params, std::uint64_t seed, std::uint64_t episode) {
    if (path.empty()) return;
    auto plugin =
        std::make_shared<PluginTeam>(open_plugin(path, std::string(to_string(t)) + " team"),
                                     PluginTeamSetup{t, name, seed, episode, physics.field,
                                                     physics.robot, params.rates.strategy_hz});
    if (plugin->chooses_corner())
      team(t).set_corner_chooser([p = plugin.get()](const agents::CornerDecisionRecord& d) {
        return p->choose_corner(d);
      });
    if (plugin->drives()) team(t).set_controller(plugin);
    plugins[static_cast<std::size_t>(t)] = std::move(plugin);
  }
  std::array<std::shared_ptr<PluginTeam>, 2> plugins;  // home, away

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

  // Of the robot that touched the ball: whether it is doing the push action. Its status is the
  // one its agent drove this step with (agents tick before the step).
  bool pushing(const engine::Event& e) const {
    return agents::is_push_action((e.team == Team::Home ? home : away).status(e.id).action);
  }

  // Where the ball's centre crossed a goal line in the step from `before` (at t0), if it did;
  // the newest crossing of each goal line is kept for the goal that follows it.
  void note_goal_line(const engine::BallState& before, double t0) {
    engine::BallState after = world.state().ball;
    for (const auto& e :
         world.events())  // the net stops a ball that went in: its height as it crossed
      if (e.kind == engine::EventKind::LineCrossed && e.line == engine::Line::Goal) after.z = e.z;
    if (const auto c =
            goal_line_crossing(before, t0, after, world.time(), physics.field.half_length()))
      crossing[c->y > 0.0 ? 1 : 0] = c;
  }

  json event_json(const referee::RefereeEvent& e) const {
    if (e.kind != referee::RefereeEventKind::Goal) return referee_event_json(e);
    return referee_event_json(e, crossing[e.y > 0.0 ? 1 : 0]);
  }

  void log_events(std::span<const agents::DecisionEvent> home_decisions,
                  std::span<const agents::DecisionEvent> away_decisions,
                  std::span<const agents::PushPlanEvent> home_plans,
                  std::span<const agents::PushPlanEvent> away_plans) {
    for (const Team t : {Team::Home, Team::Away})
      if (const auto& plugin = plugins[static_cast<std::size_t>(t)])
        for (const PluginClamp& c : plugin->take_clamps())
          if (log) log->event(plugin_clamp_event_json(t, c));
    if (!log) return;
    for (const auto& d : home_decisions) log->event(decision_event_json(Team::Home, d));
    for (const auto& d : away_decisions) log->event(decision_event_json(Team::Away, d));
    for (const auto& p : home_plans) log->event(push_plan_event_json(Team::Home, p));
    for (const auto& p : away_plans) log->event(push_plan_event_json(Team::Away, p));
    for (const auto& e : world.events()) {
      if (e.kind == engine::EventKind::Touch) log->event(touch_event_json(e, pushing(e)));
      if (e.kind == engine::EventKind::Impact) log->event(impact_event_json(e, pushing(e)));
    }
    for (const auto& e : referee_events) log->event(event_json(e));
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
  std::array<std::optional<GoalLineCrossing>, 2>
      crossing;  // the home team's goal line (-y), the away team's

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
  impl_->log_events({}, {}, {}, {});
  impl_->log_frame_if_due();
}

void MatchLoop::begin_set_piece(RefboxCommandKind kind, std::optional<Team> team, Vec2 ball) {
  impl_->deliver(impl_->referee.begin_set_piece(impl_->world, kind, team, ball));
  impl_->log_events({}, {}, {}, {});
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
  const engine::BallState ball_before = m.world.state().ball;
  m.world.step();
  m.note_goal_line(ball_before, now);
  m.phase_ends(TickPhase::EngineStep);
  m.deliver(m.referee.update(m.world));
  m.phase_ends(TickPhase::Referee);
  m.log_events(m.home.decisions(), m.away.decisions(), m.home.push_plans(), m.away.push_plans());
  m.log_frame_if_due();
  m.phase_ends(TickPhase::Logging);
}

double MatchLoop::time() const { return impl_->world.time(); }
engine::World& MatchLoop::world() { return impl_->world; }
const engine::World& MatchLoop::world() const { return impl_->world; }
const referee::Referee& MatchLoop::referee() const { return impl_->referee; }
agents::TeamAgent& MatchLoop::team(Team t) { return impl_->team(t); }
const agents::TeamAgent& MatchLoop::team(Team t) const {
  return t == Team::Home ? impl_->home : impl_->away;
}
std::span<const referee::RefereeEvent> MatchLoop::referee_events() const {
  return impl_->referee_events;
}
std::span<const engine::Event> MatchLoop::engine_events() const { return impl_->world.events(); }

json MatchLoop::event_json(const referee::RefereeEvent& e) const { return impl_->event_json(e); }
std::string_view MatchLoop::touch_how(const engine::Event& e) const {
  return logged_touch_how(e, impl_->pushing(e));
}

json MatchLoop::summary() const {
  const auto score = impl_->referee.score();
  return {{"score", {{"home", score.home}, {"away", score.away}}},
          {"duration_s", impl_->world.time()},
          {"play_mode", std::string(to_string(impl_->referee.play_mode()))}};
}

}  // namespace mslsim
