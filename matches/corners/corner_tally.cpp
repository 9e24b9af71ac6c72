#include "matches/corners/corner_tally.h"

#include "matches/corners/corner_selection.h"

#include <algorithm>
#include <stdexcept>

#include "matches/corners/corner_outcome.h"

namespace mslsim {

using nlohmann::json;

namespace {

constexpr int half_of(int draw) { return draw % 2 == 0 ? 0 : 1; }

void add_part(CornerTally::EvPart& to, const CornerTally::EvPart& from) {
  to.episodes += from.episodes;
  to.goals += from.goals;
  to.auto_goals += from.auto_goals;
  to.auto_agrees += from.auto_agrees;
  to.against_auto.both += from.against_auto.both;
  to.against_auto.a_only += from.against_auto.a_only;
  to.against_auto.b_only += from.against_auto.b_only;
  to.against_auto.neither += from.against_auto.neither;
}

// The play auto took (corner_selection.cpp): the decision's, else the record's "chosen".
const std::string& auto_chose(const CornerTally::Fact& f) {
  return f.decided ? *f.decided : f.chosen;
}

}  // namespace

CornerTally::CornerTally(std::vector<std::string> strategies, int draws)
    : names_(std::move(strategies)), draws_(std::max(1, draws)), strategies_(names_.size()) {
  for (std::size_t i = 0; i < names_.size(); ++i) {
    const int k = static_cast<int>(i);
    (names_[i] == "push" ? push_ : names_[i] == "handle" ? handle_ : auto_) = k;
    for (int o = 0; o < kCornerOutcomeCount; ++o)
      strategies_[i].outcomes[std::string(to_string(static_cast<CornerOutcome>(o)))] = 0;
  }
  pairs_.resize(names_.size() * (names_.size() > 0 ? names_.size() - 1 : 0) / 2);
}

void CornerTally::add(std::int64_t piece, const json& e) {
  const std::string name = e.at("strategy");
  const auto it = std::find(names_.begin(), names_.end(), name);
  if (it == names_.end())
    throw std::logic_error("corner tally: a record of strategy '" + name + "' not in the batch");
  const auto s = static_cast<std::size_t>(it - names_.begin());
  ++records_;
  simulated_s_ += e.value("simulated_s", 0.0);
  Fact f;
  f.piece = piece;
  const std::string outcome = e.at("outcome");
  f.goal = outcome == "goal";
  f.outcome = outcome;
  f.chosen = e.value("chosen", "none");
  if (e.contains("decision")) {
    f.decided = e["decision"]["chosen"].get<std::string>();
    f.free_choice = e["decision"]["free_choice"].get<std::string>();
  }
  Strategy& st = strategies_[s];
  ++st.n;
  ++st.outcomes[outcome];
  if (f.goal) {
    ++st.goals;
    f.time_to_goal_s = e.at("time_to_goal_s").get<double>();
    st.times.emplace_back(piece, f.time_to_goal_s);
  }
  if (name == "auto") ++st.chosen[f.chosen];
  const int episode = e.at("episode").get<int>();
  Situation& sit = pending_[episode];
  Unit& unit = sit.draws[e.value("draw", 0)];
  unit.resize(names_.size());
  unit[s] = std::move(f);
  if (++sit.arrived ==
      static_cast<std::int64_t>(draws_) * static_cast<std::int64_t>(names_.size())) {
    fold(episode, sit);
    pending_.erase(episode);
  }
}

void CornerTally::fold(int episode, const Situation& sit) {
  // Pairs: every unit both strategies played (corner_statistics' McNemar tables).
  for (const auto& [draw, unit] : sit.draws) {
    std::size_t p = 0;
    for (std::size_t i = 0; i < unit.size(); ++i)
      for (std::size_t j = i + 1; j < unit.size(); ++j, ++p)
        if (unit[i] && unit[j]) pairs_[p].add(unit[i]->goal, unit[j]->goal);
  }
  if (push_ < 0 || handle_ < 0 || auto_ < 0) return;
  // Selection: the units with all three strategies (corner_selection.h).
  struct Three {
    int draw;
    const Fact *push, *handle, *automatic;
  };
  std::vector<Three> units;
  for (const auto& [draw, unit] : sit.draws) {
    const auto& p = unit[static_cast<std::size_t>(push_)];
    const auto& h = unit[static_cast<std::size_t>(handle_)];
    const auto& a = unit[static_cast<std::size_t>(auto_)];
    if (p && h && a) units.push_back({draw, &*p, &*h, &*a});
  }
  std::array<std::array<std::int64_t, 3>, 2> half{};  // [half][push goals, handle goals, draws]
  for (const Three& u : units) {
    const bool gp = u.push->goal, gh = u.handle->goal, ga = u.automatic->goal;
    const bool go = gp || gh;
    ++units_;
    oracle_ += go;
    push_goals_ += gp;
    handle_goals_ += gh;
    auto_goals_ += ga;
    regret_.add(go, ga);
    against_push_.add(ga, gp);
    against_handle_.add(ga, gh);
    const std::string& c = auto_chose(*u.automatic);
    auto& row = by_choice_[c];
    ++row[0];
    row[1] += ga;
    row[2] += gp;
    row[3] += gh;
    const Fact* forced = c == "push" ? u.push : c == "pass" ? u.handle : nullptr;
    if (forced && forced->outcome == u.automatic->outcome)
      ++equals_chosen_;
    else
      mismatches_.emplace_back(episode, u.draw);
    for (const Fact* f : {u.push, u.handle}) {
      if (!f->decided || !u.automatic->decided) continue;
      ++free_compared_;
      free_agrees_ += *f->free_choice == *u.automatic->decided;
    }
    auto& h = half[static_cast<std::size_t>(half_of(u.draw))];
    h[0] += gp;
    h[1] += gh;
    ++h[2];
    ev_halves_[static_cast<std::size_t>(half_of(u.draw))][0] += gp;
    ev_halves_[static_cast<std::size_t>(half_of(u.draw))][1] += gh;
  }
  if (half[0][2] == 0 || half[1][2] == 0) return;
  // The cross-fitted oracle (ev_oracle.h): each half chooses, the other half is scored.
  for (int chooser = 0; chooser < 2; ++chooser) {
    const auto& c = half[static_cast<std::size_t>(chooser)];
    std::array<EvPart, 2> part{};  // [push chosen, handle chosen]
    for (const Three& u : units) {
      if (half_of(u.draw) == chooser) continue;
      for (int option = 0; option < 2; ++option) {
        const bool push = option == 0;
        const bool goal = push ? u.push->goal : u.handle->goal;
        EvPart& q = part[static_cast<std::size_t>(option)];
        ++q.episodes;
        q.goals += goal;
        q.auto_goals += u.automatic->goal;
        q.auto_agrees += auto_chose(*u.automatic) == (push ? "push" : "pass");
        q.against_auto.add(goal, u.automatic->goal);
      }
    }
    if (c[0] != c[1])
      add_part(ev_decided_, part[c[0] > c[1] ? 0 : 1]);
    else
      for (std::size_t option = 0; option < 2; ++option)
        add_part(ev_tied_[static_cast<std::size_t>(chooser)][option], part[option]);
  }
}

json CornerTally::statistics() const {
  CornerTally t = *this;  // the situations still pending (a partial batch) folded into a copy
  for (const auto& [episode, sit] : t.pending_) t.fold(episode, sit);
  t.pending_.clear();
  json stats = json::object();
  for (std::size_t i = 0; i < t.names_.size(); ++i) {
    Strategy& s = t.strategies_[i];
    std::sort(s.times.begin(), s.times.end());  // piece order, as the records'
    std::vector<double> times;
    times.reserve(s.times.size());
    for (const auto& [piece, v] : s.times) times.push_back(v);
    json outcomes = json::object();
    for (const auto& [o, k] : s.outcomes) outcomes[o] = static_cast<int>(k);
    const Interval ci = wilson_interval(s.goals, s.n);
    json j = {{"episodes", s.n},
              {"goals", s.goals},
              {"success_rate", s.n ? static_cast<double>(s.goals) / static_cast<double>(s.n) : 0.0},
              {"ci95", {ci.lo, ci.hi}},
              {"outcomes", outcomes},
              {"time_to_goal_s",
               {{"mean", times.empty() ? json(nullptr) : json(mean(times))},
                {"median", times.empty() ? json(nullptr) : json(median(times))}}}};
    if (t.names_[i] == "auto") {
      json chosen = json::object();
      for (const auto& [c, k] : s.chosen) chosen[c] = static_cast<int>(k);
      j["chosen"] = chosen;
    }
    stats[t.names_[i]] = std::move(j);
  }
  json paired = json::array();
  std::size_t p = 0;
  for (std::size_t i = 0; i < t.names_.size(); ++i)
    for (std::size_t j = i + 1; j < t.names_.size(); ++j, ++p) {
      const PairedTable& pt = t.pairs_[p];
      const Interval d = pt.difference_ci95();
      paired.push_back({{"a", t.names_[i]},
                        {"b", t.names_[j]},
                        {"both", pt.both},
                        {"a_only", pt.a_only},
                        {"b_only", pt.b_only},
                        {"neither", pt.neither},
                        {"mcnemar_p", pt.mcnemar_p()},
                        {"difference", pt.difference()},
                        {"difference_ci95", {d.lo, d.hi}}});
    }
  return {{"strategies", stats}, {"paired", paired}, {"selection", t.selection_json()}};
}

json CornerTally::selection_json() const {
  const std::int64_t n = units_;
  if (n == 0) return nullptr;
  json by_choice = json::object();
  for (const auto& [c, row] : by_choice_)
    by_choice[c] = {{"episodes", static_cast<int>(row[0])},
                    {"auto_goals", static_cast<int>(row[1])},
                    {"push_goals", static_cast<int>(row[2])},
                    {"handle_goals", static_cast<int>(row[3])}};
  std::vector<std::pair<int, int>> order = mismatches_;
  std::sort(order.begin(), order.end());  // (episode, draw) order, as corner_selection's
  json mismatches = json::array();
  for (const auto& [episode, draw] : order) mismatches.push_back(episode);
  SelectionCounts c{.episodes = n,
                    .oracle = oracle_,
                    .auto_goals = auto_goals_,
                    .push_goals = push_goals_,
                    .handle_goals = handle_goals_,
                    .regret = regret_,
                    .against_push = against_push_,
                    .against_handle = against_handle_,
                    .by_choice = by_choice,
                    .mismatches = mismatches,
                    .equals_chosen = equals_chosen_,
                    .free_compared = free_compared_,
                    .free_agrees = free_agrees_,
                    .ev = {}};
  // The tied halves take the play their half favoured over the whole batch (the push on a tie).
  EvPart ev = ev_decided_;
  for (std::size_t chooser = 0; chooser < 2; ++chooser) {
    const bool push = ev_halves_[chooser][0] >= ev_halves_[chooser][1];
    add_part(ev, ev_tied_[chooser][push ? 0 : 1]);
  }
  c.ev = {.episodes = ev.episodes,
          .goals = ev.goals,
          .auto_goals = ev.auto_goals,
          .auto_agrees = ev.auto_agrees,
          .against_auto = ev.against_auto};
  return selection_block(c);
}

}  // namespace mslsim
