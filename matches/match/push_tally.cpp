#include "matches/match/push_tally.h"

namespace mslsim {

namespace {
std::size_t index(Team t) { return t == Team::Home ? 0 : 1; }
}  // namespace

void PushTally::see_tick(const MatchLoop& loop) {
  for (Team t : {Team::Home, Team::Away})
    teams_[index(t)].started += static_cast<int>(loop.team(t).push_plans().size());
  for (const auto& e : loop.engine_events()) {
    if (e.kind != engine::EventKind::Touch) continue;
    const bool push = loop.touch_how(e) == "push";
    teams_[index(e.team)].touched += push;
    last_ = Touch{e.team, push};
  }
  for (const auto& e : loop.referee_events())
    if (e.kind == referee::RefereeEventKind::Goal && e.valid && e.team && last_ && last_->push &&
        last_->team == *e.team)
      ++teams_[index(*e.team)].scored;
}

nlohmann::json PushTally::to_json() const {
  nlohmann::json out;
  for (Team t : {Team::Home, Team::Away}) {
    const Counts& c = teams_[index(t)];
    out[std::string(to_string(t))] = {
        {"started", c.started}, {"touched", c.touched}, {"scored", c.scored}};
  }
  return out;
}

}  // namespace mslsim
