#include "matches/tournament/tournament_tally.h"

#include <algorithm>
#include <stdexcept>

namespace mslsim {

using nlohmann::json;

namespace {

// A round's records in the canonical order (a failed record's place does not matter to the tally).
void sort_canonical(std::vector<json>& records) {
  std::sort(records.begin(), records.end(), [](const json& a, const json& b) {
    const bool fa = a.contains("failure"), fb = b.contains("failure");
    if (fa || fb) return fa && !fb;
    return StandingsTally::canonical_less(a, b);
  });
}

}  // namespace

TournamentTally::TournamentTally(const std::vector<std::string>& teams,
                                 std::int64_t games_per_round, double prior_draws)
    : tally_(teams, prior_draws), games_per_round_(games_per_round) {
  if (games_per_round < 1) throw std::logic_error("tournament tally: a round without games");
}

void TournamentTally::add(std::int64_t piece, const json& record) {
  ++records_;
  simulated_s_ += record.value("simulated_s", 0.0);
  json r = record;
  r.erase("simulated_s");  // timing, not a result
  pending_[piece / games_per_round_].push_back(std::move(r));
  fold_ready();
}

void TournamentTally::fold_ready() {
  for (auto it = pending_.find(next_round_);
       it != pending_.end() && static_cast<std::int64_t>(it->second.size()) == games_per_round_;
       it = pending_.find(++next_round_)) {
    sort_canonical(it->second);
    for (const json& g : it->second) tally_.add(g);
    pending_.erase(it);
  }
}

json TournamentTally::standings() const {
  // Every held round comes after every folded one: in canonical order they follow them.
  std::vector<json> rest;
  for (const auto& [round, records] : pending_)
    rest.insert(rest.end(), records.begin(), records.end());
  sort_canonical(rest);
  StandingsTally t = tally_;
  for (const json& g : rest) t.add(g);
  return t.result();
}

std::size_t TournamentTally::pending() const {
  std::size_t n = 0;
  for (const auto& [round, records] : pending_) n += records.size();
  return n;
}

}  // namespace mslsim
