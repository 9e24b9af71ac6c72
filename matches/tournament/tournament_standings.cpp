#include "matches/tournament/tournament_standings.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "matches/config/config.h"
#include "matches/tournament/rating.h"
#include "matches/statistics.h"

namespace mslsim {

using nlohmann::json;

namespace {

// Ratings closer than this are equal in the order (the fit's own convergence is far finer):
// a balanced round robin's equal scores give equal ratings up to rounding.
constexpr double kRatingTieResolution = 1e-9;

// Adds every number of `from` into `into` (objects recursively); integers stay integers.
void add_numbers(json& into, const json& from) {
  for (const auto& [key, v] : from.items()) {
    if (v.is_object()) {
      if (!into.contains(key)) into[key] = json::object();
      add_numbers(into[key], v);
    } else if (v.is_number_integer() && (!into.contains(key) || into[key].is_number_integer())) {
      into[key] = into.value(key, std::int64_t{0}) + v.get<std::int64_t>();
    } else if (v.is_number()) {
      into[key] = into.value(key, 0.0) + v.get<double>();
    }
  }
}

int goals_of(const json& g, const char* key) {
  if (!g.contains(key) || !g[key].is_number_integer())
    throw InputError(std::string("a game record has no \"") + key + "\"");
  return g[key].get<int>();
}

}  // namespace

StandingsTally::StandingsTally(const std::vector<std::string>& team_names, double prior_draws)
    : names_(team_names), prior_draws_(prior_draws) {
  std::sort(names_.begin(), names_.end());
  const auto n = names_.size();
  tally_.resize(n);
  kpis_.assign(n, json::object());
  possession_both_.assign(n, 0.0);
}

int StandingsTally::index_of(const json& name) const {
  const auto it = std::lower_bound(names_.begin(), names_.end(), name.get<std::string>());
  if (it == names_.end() || *it != name.get<std::string>())
    throw InputError("a game names team '" + name.get<std::string>() +
                     "', which is not in the tournament");
  return static_cast<int>(it - names_.begin());
}

bool StandingsTally::canonical_less(const json& a, const json& b) {
  const auto key = [](const json& g) {
    return std::tuple(g["game"].get<std::int64_t>(), g["home"].get<std::string>(),
                      g["away"].get<std::string>());
  };
  return key(a) < key(b);
}

void StandingsTally::add(const json& g) {
  if (g.contains("failure")) {
    ++failed_;
    return;
  }
  ++played_;
  const int h = index_of(g["home"]), a = index_of(g["away"]);
  const int hg = goals_of(g, "home_goals"), ag = goals_of(g, "away_goals");
  for (const auto& [me, mine, theirs] : {std::tuple(h, hg, ag), std::tuple(a, ag, hg)}) {
    Tally& t = tally_[static_cast<std::size_t>(me)];
    ++t.played;
    t.goals_for += mine;
    t.goals_against += theirs;
    (mine > theirs ? t.won : mine < theirs ? t.lost : t.drawn) += 1;
  }
  if (g.contains("kpi")) {
    const json& k = g["kpi"];
    add_numbers(kpis_[static_cast<std::size_t>(h)], k["home"]);
    add_numbers(kpis_[static_cast<std::size_t>(a)], k["away"]);
    const double both = k["home"].value("possession_s", 0.0) + k["away"].value("possession_s", 0.0);
    possession_both_[static_cast<std::size_t>(h)] += both;
    possession_both_[static_cast<std::size_t>(a)] += both;
  }
  const int lo = std::min(h, a), hi = std::max(h, a);
  PairGames& p = by_pair_[{lo, hi}];
  p.differences.push_back(lo == h ? hg - ag : ag - hg);
  p.a_goals += lo == h ? hg : ag;
  p.b_goals += lo == h ? ag : hg;
}

json StandingsTally::result() const {
  const auto& names = names_;
  const int n = static_cast<int>(names.size());
  std::vector<PairRecord> pairs;
  for (const auto& [ab, p] : by_pair_) {
    double score = 0.0;
    for (int d : p.differences) score += d > 0 ? 1.0 : d == 0 ? 0.5 : 0.0;
    pairs.push_back({ab.first, ab.second, score, static_cast<double>(p.differences.size())});
  }
  BradleyTerryFit fit;
  try {
    fit = fit_bradley_terry(std::max(1, n), pairs, prior_draws_);
  } catch (const std::domain_error& e) {
    throw InputError("tournament.rating_prior_draws = " + json(prior_draws_).dump() + ": " +
                     e.what());
  }

  std::vector<int> order(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) order[static_cast<std::size_t>(i)] = i;
  const auto rank_key = [&](int i) {
    const Tally& t = tally_[static_cast<std::size_t>(i)];
    return std::tuple(-std::llround(fit.theta(i) / kRatingTieResolution), -t.points(),
                      -(t.goals_for - t.goals_against), -t.goals_for,
                      names[static_cast<std::size_t>(i)]);
  };
  std::sort(order.begin(), order.end(), [&](int a, int b) { return rank_key(a) < rank_key(b); });

  json standings = json::array();
  json kpi_block = json::object();
  for (int i : order) {
    const Tally& t = tally_[static_cast<std::size_t>(i)];
    standings.push_back({{"team", names[static_cast<std::size_t>(i)]},
                         {"played", t.played},
                         {"won", t.won},
                         {"drawn", t.drawn},
                         {"lost", t.lost},
                         {"goals_for", t.goals_for},
                         {"goals_against", t.goals_against},
                         {"goal_difference", t.goals_for - t.goals_against},
                         {"points", t.points()},
                         {"score", t.score()},
                         {"rating", fit.theta(i)},
                         {"rating_ci", {fit.lo(i), fit.hi(i)}}});
    json k = kpis_[static_cast<std::size_t>(i)];
    if (k.contains("possession_s")) {
      const double both = possession_both_[static_cast<std::size_t>(i)];
      k["possession_share"] = both > 0 ? k["possession_s"].get<double>() / both : 0.0;
    }
    kpi_block[names[static_cast<std::size_t>(i)]] = std::move(k);
  }
  json pairings = json::array();
  for (const auto& [ab, p] : by_pair_) {
    int a_wins = 0, draws = 0, b_wins = 0;
    std::vector<double> d;
    for (int x : p.differences) {
      (x > 0 ? a_wins : x == 0 ? draws : b_wins) += 1;
      d.push_back(x);
    }
    const MeanInterval m = mean_t_interval(d);
    pairings.push_back({{"a", names[static_cast<std::size_t>(ab.first)]},
                        {"b", names[static_cast<std::size_t>(ab.second)]},
                        {"games", p.differences.size()},
                        {"a_wins", a_wins},
                        {"draws", draws},
                        {"b_wins", b_wins},
                        {"a_goals", p.a_goals},
                        {"b_goals", p.b_goals},
                        {"mean_goal_difference", m.mean},
                        {"ci95", m.ci ? json{m.ci->lo, m.ci->hi} : json(nullptr)}});
  }
  return {{"standings", standings},
          {"pairings", pairings},
          {"kpis", kpi_block},
          {"rating",
           {{"model", "bradley_terry"},
            {"draw", "half a win to each"},
            {"scale",
             "natural log-strength, mean 0: P(i beats j) = 1 / (1 + exp(rating_j - rating_i))"},
            {"prior_draws", prior_draws_},
            {"interval", "95% Wald, observed information under sum(rating) = 0"}}},
          {"games_played", played_},
          {"games_failed", failed_}};
}

json tournament_standings(const std::vector<std::string>& team_names,
                          const std::vector<json>& records, double prior_draws) {
  StandingsTally tally(team_names, prior_draws);
  std::vector<const json*> games;
  for (const auto& r : records) {
    if (r.is_null()) continue;
    if (r.contains("failure"))
      tally.add(r);  // counted, not tallied: its place in the order does not matter
    else
      games.push_back(&r);
  }
  std::sort(games.begin(), games.end(),
            [](const json* a, const json* b) { return StandingsTally::canonical_less(*a, *b); });
  for (const json* g : games) tally.add(*g);
  return tally.result();
}

namespace {

// A rating as the table shows it (three decimals): no "-0.000" for a rounding residue.
double shown(double x) { return std::abs(x) < 5e-4 ? 0.0 : x; }

std::string signed_int(int v) {
  std::ostringstream o;
  o << std::showpos << v;
  return o.str();
}

}  // namespace

std::string standings_table(const json& r) {
  std::ostringstream o;
  std::size_t width = 4;
  for (const auto& s : r["standings"]) width = std::max(width, s["team"].get<std::string>().size());
  o << std::fixed << "  # " << std::left << std::setw(static_cast<int>(width)) << "team"
    << std::right << "     P    W    D    L    GF    GA    GD   Pts   rating  95% interval\n";
  int rank = 0;
  for (const auto& s : r["standings"]) {
    o << std::setw(3) << ++rank << " " << std::left << std::setw(static_cast<int>(width))
      << s["team"].get<std::string>() << std::right << std::setw(6) << s["played"].get<int>()
      << std::setw(5) << s["won"].get<int>() << std::setw(5) << s["drawn"].get<int>()
      << std::setw(5) << s["lost"].get<int>() << std::setw(6) << s["goals_for"].get<int>()
      << std::setw(6) << s["goals_against"].get<int>() << std::setw(6)
      << signed_int(s["goal_difference"].get<int>()) << std::setw(6) << s["points"].get<int>()
      << std::setprecision(3) << std::showpos << std::setw(9) << shown(s["rating"].get<double>())
      << "  [" << shown(s["rating_ci"][0].get<double>()) << ", "
      << shown(s["rating_ci"][1].get<double>()) << "]" << std::noshowpos << "\n";
  }
  if (!r["pairings"].empty())
    o << "pairings (mean goal difference a - b per game, 95% t interval):\n";
  for (const auto& p : r["pairings"]) {
    o << "  " << p["a"].get<std::string>() << " vs " << p["b"].get<std::string>() << ": "
      << p["games"].get<int>() << " games, " << p["a_wins"].get<int>() << "-"
      << p["draws"].get<int>() << "-" << p["b_wins"].get<int>() << " (w-d-l), goals "
      << p["a_goals"].get<int>() << ":" << p["b_goals"].get<int>() << ", mean "
      << std::setprecision(2) << std::showpos << p["mean_goal_difference"].get<double>();
    if (p["ci95"].is_array())
      o << " [" << p["ci95"][0].get<double>() << ", " << p["ci95"][1].get<double>() << "]";
    o << std::noshowpos << "\n";
  }
  if (!r["kpis"].empty()) {
    o << "KPIs summed over each team's games (on target / completed / scored of the column "
         "before):\n"
      << "    " << std::left << std::setw(static_cast<int>(width)) << "team" << std::right
      << "  shots  on_t  passes  compl  pushes  scored  possession  corners  fouls  distance_m\n";
    for (const auto& s : r["standings"]) {
      const std::string team = s["team"].get<std::string>();
      if (!r["kpis"].contains(team) || !r["kpis"][team].contains("shots")) continue;
      const json& k = r["kpis"][team];
      const auto count = [&](const char* key) { return k.value(key, std::int64_t{0}); };
      const std::int64_t corners =
          k.contains("set_pieces") ? k["set_pieces"].value("corner", std::int64_t{0}) : 0;
      o << "    " << std::left << std::setw(static_cast<int>(width)) << team << std::right
        << std::setw(7) << count("shots") << std::setw(6) << count("shots_on_target")
        << std::setw(8) << count("passes") << std::setw(7) << count("passes_completed")
        << std::setw(8) << count("pushes") << std::setw(8) << count("pushes_scored")
        << std::setprecision(1) << std::setw(11) << 100.0 * k.value("possession_share", 0.0) << "%"
        << std::setw(9) << corners << std::setw(7) << count("fouls") << std::setprecision(0)
        << std::setw(12) << k.value("distance_m", 0.0) << "\n";
    }
  }
  return o.str();
}

}  // namespace mslsim
