#include "matches/corners/corner_outcome.h"

namespace mslsim {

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

void CornerJudge::watch_start(std::span<const referee::RefereeEvent> referee_events) {
  for (const auto& e : referee_events)
    if (e.kind == referee::RefereeEventKind::Refbox && e.command.kind == RefboxCommandKind::Start &&
        !start_)
      start_ = e.t;
}

void CornerJudge::see_tick(double now, std::span<const referee::RefereeEvent> referee_events,
                           std::span<const engine::Event> engine_events) {
  watch_start(referee_events);
  if (!start_ || outcome_) return;
  for (const auto& e : referee_events) {
    if (outcome_) break;
    if (e.kind == referee::RefereeEventKind::Goal) {
      if (e.valid && e.team == Team::Home) {
        outcome_ = CornerOutcome::Goal;
        time_to_goal_ = e.t - *start_;
      } else {
        outcome_ = CornerOutcome::Out;  // an invalid goal or an own goal ends the attack
      }
    } else if (e.kind == referee::RefereeEventKind::Out) {
      outcome_ = CornerOutcome::Out;
    } else if (e.kind == referee::RefereeEventKind::Foul) {
      // A foul stops the corner: the attack is over (the defence's foul blocked it).
      outcome_ = (e.robot && e.robot->team == Team::Away) ? CornerOutcome::Blocked
                                                          : CornerOutcome::Intercepted;
    }
  }
  if (outcome_) return;
  for (const auto& e : engine_events) {
    if (e.kind != engine::EventKind::Touch || e.team != Team::Away) continue;
    if (e.id == away_keeper_)
      outcome_ = CornerOutcome::Saved;
    else if (e.how == engine::TouchHow::Capture)
      outcome_ = CornerOutcome::Intercepted;
    else
      outcome_ = CornerOutcome::Blocked;
    return;
  }
  if (now - *start_ >= duration_) outcome_ = CornerOutcome::Timeout;
}

}  // namespace mslsim
