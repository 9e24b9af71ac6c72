#include "matches/corners/ev_oracle.h"

#include <array>
#include <map>

namespace mslsim {

namespace {

constexpr int half_of(int draw) { return draw % 2 == 0 ? 0 : 1; }

struct HalfGoals {
  std::int64_t push = 0, handle = 0;
  int draws = 0;
};

}  // namespace

CrossFitOracle cross_fitted_oracle(const std::vector<DrawOutcome>& draws) {
  std::map<int, std::vector<const DrawOutcome*>> by_situation;
  std::array<HalfGoals, 2> batch{};  // each half's goals over the whole batch: the tie rule
  for (const DrawOutcome& d : draws) {
    by_situation[d.episode].push_back(&d);
    HalfGoals& h = batch[half_of(d.draw)];
    h.push += d.push;
    h.handle += d.handle;
  }
  CrossFitOracle out;
  for (const auto& [episode, units] : by_situation) {
    std::array<HalfGoals, 2> half{};
    for (const DrawOutcome* d : units) {
      HalfGoals& h = half[half_of(d->draw)];
      h.push += d->push;
      h.handle += d->handle;
      ++h.draws;
    }
    if (half[0].draws == 0 || half[1].draws == 0) continue;
    for (int chooser = 0; chooser < 2; ++chooser) {
      const HalfGoals& c = half[chooser];
      const HalfGoals& tie = batch[chooser];
      const bool push = c.push != c.handle ? c.push > c.handle : tie.push >= tie.handle;
      for (const DrawOutcome* d : units) {
        if (half_of(d->draw) == chooser) continue;
        const bool goal = push ? d->push : d->handle;
        ++out.episodes;
        out.goals += goal;
        out.auto_goals += d->automatic;
        out.auto_agrees += d->auto_chosen == (push ? "push" : "pass");
        out.against_auto.add(goal, d->automatic);
      }
    }
  }
  return out;
}

}  // namespace mslsim
