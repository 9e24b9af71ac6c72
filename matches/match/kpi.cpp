#include "matches/match/kpi.h"

#include <algorithm>
#include <cmath>

#include "matches/match/match_loop.h"

namespace mslsim {

using agents::ActionKind;
using nlohmann::json;

std::string_view to_string(SetPieceKind k) {
  switch (k) {
    case SetPieceKind::Kickoff: return "kickoff";
    case SetPieceKind::FreeKick: return "free_kick";
    case SetPieceKind::GoalKick: return "goal_kick";
    case SetPieceKind::ThrowIn: return "throw_in";
    case SetPieceKind::Corner: return "corner";
    case SetPieceKind::Penalty: return "penalty";
  }
  return "?";
}

namespace {

std::size_t slot(Team t, int id) {
  return static_cast<std::size_t>((t == Team::Home ? 0 : kRobotsPerTeam) + id - 1);
}

bool is_push(ActionKind a) { return a == ActionKind::PushStatic || a == ActionKind::PushDynamic; }
bool is_shot_kick(ActionKind a) { return a == ActionKind::Shoot || a == ActionKind::Lob; }
bool is_pass_kick(ActionKind a) {
  return a == ActionKind::Pass || a == ActionKind::PassForPush || a == ActionKind::LobPass;
}

std::optional<SetPieceKind> set_piece_of(RefboxCommandKind k) {
  switch (k) {
    case RefboxCommandKind::Kickoff: return SetPieceKind::Kickoff;
    case RefboxCommandKind::Freekick: return SetPieceKind::FreeKick;
    case RefboxCommandKind::Goalkick: return SetPieceKind::GoalKick;
    case RefboxCommandKind::Throwin: return SetPieceKind::ThrowIn;
    case RefboxCommandKind::Corner: return SetPieceKind::Corner;
    case RefboxCommandKind::Penalty: return SetPieceKind::Penalty;
    default: return std::nullopt;
  }
}

}  // namespace

void KpiCollector::on_touch(const engine::Event& e, ActionKind action) {
  const Contact by{e.team, e.id};
  const bool new_contact = last_touch_ != by;
  // Another robot's touch decides the pending shot or pass.
  if (pending_ != Pending::None && by != pending_by_) {
    if (pending_ == Pending::Shot && by.team != pending_by_.team && by.id == goalkeeper_id_)
      ++kpis_.of(pending_by_.team).shots_on_target;  // saved
    if (pending_ == Pending::Pass && by.team == pending_by_.team &&
        (e.how == engine::TouchHow::Capture || is_push(action)))
      ++kpis_.of(pending_by_.team).passes_completed;
    drop_pending();
  }
  TeamKpis& k = kpis_.of(by.team);
  if (is_push(action) && new_contact) {
    ++k.pushes;
    ++k.shots;
    pending_ = Pending::Shot;
    pending_by_ = by;
    pending_push_ = true;
  } else if (e.how == engine::TouchHow::Kick) {
    pending_ = Pending::None;
    if (is_shot_kick(action)) {
      ++k.shots;
      pending_ = Pending::Shot;
    } else if (is_pass_kick(action)) {
      ++k.passes;
      pending_ = Pending::Pass;
    }
    pending_by_ = by;
    pending_push_ = false;
  }
  last_touch_ = by;
}

void KpiCollector::on_goal_entered(const engine::Event& e) {
  // y > 0: the away team's goal, attacked by home (docs/design.md §2).
  const Team attacking = e.y > 0 ? Team::Home : Team::Away;
  if (pending_ == Pending::Shot && pending_by_.team == attacking) {
    ++kpis_.of(attacking).shots_on_target;
    if (pending_push_) goal_from_push_ = pending_by_;
  }
  drop_pending();
}

void KpiCollector::on_referee(const referee::RefereeEvent& e) {
  using referee::RefereeEventKind;
  switch (e.kind) {
    case RefereeEventKind::Goal:
      if (!e.valid || !e.team) break;
      ++kpis_.of(*e.team).goals;
      if (goal_from_push_ && e.robot && goal_from_push_->team == *e.team &&
          e.robot->team == goal_from_push_->team && e.robot->id == goal_from_push_->id)
        ++kpis_.of(*e.team).pushes_scored;
      break;
    case RefereeEventKind::Foul: {
      const std::optional<Team> t = e.robot ? std::optional<Team>(e.robot->team) : e.team;
      if (t) ++kpis_.of(*t).fouls;
      break;
    }
    case RefereeEventKind::Refbox:
      drop_pending();
      last_touch_.reset();  // possession starts afresh with the restart's first touch
      if (const auto kind = set_piece_of(e.command.kind); kind && e.command.team)
        ++kpis_.of(*e.command.team).set_pieces[static_cast<std::size_t>(*kind)];
      break;
    case RefereeEventKind::Out: drop_pending(); break;
    default: break;
  }
}

void KpiCollector::on_step(const KpiStep& s) {
  // The robots' paths.
  for (const auto& r : s.robots) {
    auto& last = last_pos_[slot(r.team, r.id)];
    if (!r.active) {
      last.reset();
      continue;
    }
    if (last) kpis_.of(r.team).distance_m += std::hypot(r.x - (*last)[0], r.y - (*last)[1]);
    last = std::array<double, 2>{r.x, r.y};
  }
  // A goal wins over the line crossing of the same step (the engine reports both).
  const bool goal_entered =
      std::any_of(s.engine_events.begin(), s.engine_events.end(),
                  [](const engine::Event& e) { return e.kind == engine::EventKind::GoalEntered; });
  goal_from_push_.reset();
  for (const auto& e : s.engine_events) {
    if (e.kind == engine::EventKind::Touch)
      on_touch(e, s.actions[slot(e.team, e.id)]);
    else if (e.kind == engine::EventKind::GoalEntered)
      on_goal_entered(e);
    else if (e.kind == engine::EventKind::LineCrossed && !goal_entered)
      drop_pending();
  }
  for (const auto& e : s.referee_events) on_referee(e);
  const double dt = last_t_ ? s.t - *last_t_ : 0.0;
  last_t_ = s.t;
  if (s.play_mode == referee::PlayMode::Play && last_touch_)
    kpis_.of(last_touch_->team).possession_s += dt;
}

KpiStep kpi_step(const MatchLoop& loop) {
  KpiStep s;
  s.t = loop.time();
  s.play_mode = loop.referee().play_mode();
  s.robots = loop.world().state().robots;
  s.engine_events = loop.engine_events();
  s.referee_events = loop.referee_events();
  for (const auto& e : s.engine_events)
    if (e.kind == engine::EventKind::Touch)
      s.actions[slot(e.team, e.id)] = loop.team(e.team).status(e.id).action;
  return s;
}

json kpi_json(const TeamKpis& k, const TeamKpis& opponent) {
  json set_pieces = json::object();
  for (int i = 0; i < kSetPieceKinds; ++i)
    set_pieces[std::string(to_string(static_cast<SetPieceKind>(i)))] =
        k.set_pieces[static_cast<std::size_t>(i)];
  const double both = k.possession_s + opponent.possession_s;
  return {{"shots", k.shots},
          {"shots_on_target", k.shots_on_target},
          {"passes", k.passes},
          {"passes_completed", k.passes_completed},
          {"pushes", k.pushes},
          {"pushes_scored", k.pushes_scored},
          {"possession_s", k.possession_s},
          {"possession_share", both > 0 ? k.possession_s / both : 0.0},
          {"set_pieces", set_pieces},
          {"fouls", k.fouls},
          {"distance_m", k.distance_m}};
}

}  // namespace mslsim
