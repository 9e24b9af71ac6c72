// The tournament (matches/tournament.h): seeds shared by both orders of a pairing and each game
// the `mslsim match` of its seed; the same result whatever the thread count and however often it
// was stopped and resumed; --vary's names and scoping; bad input refused with its name.
#include <algorithm>
#include <atomic>
#include <filesystem>
#include <set>

#include <gtest/gtest.h>

#include "matches/batch.h"
#include "matches/match_runner.h"
#include "matches/tournament.h"
#include "matches/tournament_ledger.h"
#include "matches/tournament_standings.h"

namespace mslsim {
namespace {

using nlohmann::json;

constexpr const char* kPushKey = "agents.skill_selector.weights.push";

TournamentRequest small_request(int games = 1) {
  TournamentRequest r;
  r.config = Config::defaults();
  r.config.set_value("referee.half_duration", 4.0, "test");
  r.seed = 11;
  r.teams = {"thesis2013", "push_averse", "rigid_planner"};
  r.games = games;
  r.threads = 1;
  return r;
}

json without_timing(json r) {
  r.erase("timing");
  return r;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Tournament, GameSeedsAreSharedByBothOrdersAndNothingElse) {
  std::set<std::uint64_t> seen;
  for (std::uint64_t master : {1ull, 2ull, ~0ull})
    for (std::int64_t k = 0; k < 20; ++k)
      for (const auto& [a, b] : {std::pair("A", "B"), std::pair("A", "C"), std::pair("B", "C")}) {
        const std::uint64_t s = game_seed(master, k, a, b);
        EXPECT_EQ(s, game_seed(master, k, b, a));
        EXPECT_LT(s, 1ull << 53);  // exact in a double: jq and JavaScript read it as it is
        EXPECT_TRUE(seen.insert(s).second) << "seed repeated: " << master << " " << k << " " << a << b;
      }
}

TEST(Tournament, PiecesGoRoundByRoundAndBothOrdersOfAGameShareItsSeed) {
  const TournamentBatch batch(small_request(2));
  ASSERT_EQ(batch.pieces(), 3 * 2 * 2);
  std::map<std::tuple<std::int64_t, std::string, std::string>, std::uint64_t> seeds;
  std::set<std::tuple<std::int64_t, std::string, std::string>> games;
  // The first round: every ordered pair's game 0, a pairing's two orders with one seed.
  for (std::int64_t p = 0; p < 6; ++p) {
    const json r = batch.play(p);
    EXPECT_EQ(r["game"], 0);
    EXPECT_FALSE(r.contains("failure")) << r.dump();
    games.insert({r["game"].get<std::int64_t>(), r["home"].get<std::string>(), r["away"].get<std::string>()});
    const auto& [lo, hi] = std::minmax(r["home"].get<std::string>(), r["away"].get<std::string>());
    const auto key = std::tuple(r["game"].get<std::int64_t>(), lo, hi);
    if (seeds.count(key)) {
      EXPECT_EQ(seeds[key], r["seed"].get<std::uint64_t>());
    } else {
      seeds[key] = r["seed"].get<std::uint64_t>();
    }
  }
  EXPECT_EQ(games.size(), 6u);  // every ordered pair once
  EXPECT_EQ(seeds.size(), 3u);  // one seed per unordered pair
}

TEST(Tournament, EveryBlockOfTeamsPiecesGivesEachTeamOneHomeAndOneAwayGame) {
  TournamentRequest req = small_request(2);
  req.teams = {"thesis2013", "push_averse", "rigid_planner"};
  req.vary = {parse_vary("agents.skill_selector.weights.push=0.25,1", req.config)};  // 6 teams
  const TournamentBatch batch(req);
  const int n = static_cast<int>(batch.entrants().size());
  std::set<std::pair<int, int>> round;
  for (std::int64_t p = 0; p < batch.pieces(); ++p) {
    if (p % (n * (n - 1)) == 0) round.clear();
    if (p % n == 0) {
      std::vector<int> home(static_cast<std::size_t>(n), 0), away(static_cast<std::size_t>(n), 0);
      for (std::int64_t q = p; q < p + n; ++q) {
        const auto [h, a] = batch.teams_of(q);
        ++home[static_cast<std::size_t>(h)];
        ++away[static_cast<std::size_t>(a)];
      }
      EXPECT_EQ(home, std::vector<int>(static_cast<std::size_t>(n), 1)) << "block at " << p;
      EXPECT_EQ(away, std::vector<int>(static_cast<std::size_t>(n), 1)) << "block at " << p;
    }
    const auto [h, a] = batch.teams_of(p);
    EXPECT_NE(h, a);
    EXPECT_TRUE(round.insert({h, a}).second) << "pair repeated within a round at piece " << p;
  }
  EXPECT_EQ(round.size(), static_cast<std::size_t>(n * (n - 1)));
}

TEST(Tournament, AGameIsTheMatchOfItsSeed) {
  // A second runner: `mslsim match --seed S --home A --away B` (match_runner) plays the game again.
  const TournamentRequest req = small_request();
  const TournamentBatch batch(req);
  for (std::int64_t p : {0, 3}) {
    const json g = batch.play(p);
    const json m = play_match({req.config, g["seed"].get<std::uint64_t>(), g["home"].get<std::string>(),
                               g["away"].get<std::string>(), std::nullopt});
    EXPECT_EQ(g["home_goals"], m["score"]["home"]);
    EXPECT_EQ(g["away_goals"], m["score"]["away"]);
    EXPECT_DOUBLE_EQ(g["simulated_s"].get<double>(), m["simulated_s"].get<double>());
  }
}

TEST(Tournament, TheResultDoesNotDependOnTheThreads) {
  TournamentRequest one = small_request(), two = small_request();
  two.threads = 2;
  const json a = run_tournament(one), b = run_tournament(two);
  EXPECT_EQ(without_timing(a), without_timing(b));
  EXPECT_EQ(a["schema"], "mslsim.tournament/1");
  EXPECT_EQ(a["games_total"], 6);
  EXPECT_EQ(a["games_played"], 6);
  EXPECT_TRUE(a["complete"].get<bool>());
  EXPECT_EQ(a["standings"].size(), 3u);
  EXPECT_EQ(a["pairings"].size(), 3u);
  for (const auto& s : a["standings"]) {
    EXPECT_EQ(s["played"], 4);
    EXPECT_EQ(s["won"].get<int>() + s["drawn"].get<int>() + s["lost"].get<int>(), 4);
    EXPECT_LE(s["rating_ci"][0].get<double>(), s["rating"].get<double>());
    EXPECT_GE(s["rating_ci"][1].get<double>(), s["rating"].get<double>());
    EXPECT_TRUE(a["kpis"].contains(s["team"].get<std::string>()));
  }
}

TEST(Tournament, StoppedAndResumedEqualsUninterrupted) {
  const TournamentRequest req = small_request();
  const json whole = run_tournament(req);
  // Stop after a few games (as SIGINT would), keep what finished (as the ledger would), resume.
  const TournamentBatch batch(req);
  for (int stop_after : {0, 2, 5}) {
    std::atomic<int> asked{0};
    BatchHooks hooks;
    hooks.stop_requested = [&] { return asked++ >= stop_after; };
    std::map<std::int64_t, json> kept;
    hooks.finished = [&](std::int64_t i, const json& r) { kept[i] = json::parse(r.dump()); };  // a round trip as text
    const BatchOutcome part = run_batch(batch.pieces(), [&](std::int64_t i) { return batch.play(i); }, 1, {}, hooks);
    EXPECT_FALSE(part.complete);
    EXPECT_EQ(static_cast<int>(kept.size()), stop_after);
    const json partial = batch.result(part.records, 0.0);
    EXPECT_FALSE(partial["complete"].get<bool>());
    EXPECT_EQ(partial["games_played"], stop_after);
    const BatchOutcome rest = run_batch(batch.pieces(), [&](std::int64_t i) { return batch.play(i); }, 2, kept);
    EXPECT_EQ(rest.played, batch.pieces() - stop_after);
    EXPECT_EQ(without_timing(batch.result(rest.records, 0.0)), without_timing(whole)) << "stopped after " << stop_after;
  }
}

TEST(Tournament, ALedgerStoppedAndResumedEqualsUninterrupted) {
  if (!game_ledger_available()) GTEST_SKIP() << "this build has no ledger (matches/ledger.h)";
  const TournamentRequest req = small_request();
  const json whole = run_tournament(req);
  for (int stop_after : {0, 4}) {
    const std::string path = std::string(MSLSIM_TEST_TMPDIR) + "/tournament_resume_" + std::to_string(stop_after) + ".sqlite";
    for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path + suffix);
    TournamentRequest first = req;
    first.ledger = path;
    std::atomic<int> asked{0};
    first.stop_requested = [&] { return asked++ >= stop_after; };
    const json part = run_tournament(first);
    EXPECT_FALSE(part["complete"].get<bool>());
    EXPECT_EQ(part["games_played"], stop_after);
    TournamentRequest again = req;
    again.ledger = path;
    again.resume = true;
    again.threads = 2;
    const json resumed = run_tournament(again);
    EXPECT_EQ(resumed["timing"]["games_from_ledger"], stop_after);
    EXPECT_EQ(without_timing(resumed), without_timing(whole)) << "stopped after " << stop_after;
    // `mslsim standings` recomputes the same table from the ledger's games table.
    std::vector<std::string> names;
    for (const auto& t : whole["teams"]) names.push_back(t["name"]);
    const json from_table = tournament_standings(names, read_ledger_games(path), 1.0);
    for (const char* block : {"standings", "pairings", "kpis"}) EXPECT_EQ(from_table[block], whole[block]) << block;
  }
}

TEST(Tournament, VariantsAreNamedAndScopedToTheirOwnTeam) {
  TournamentRequest req = small_request();
  req.teams = {"thesis2013", "push_averse"};
  req.vary = {parse_vary(std::string(kPushKey) + "=0.25,2", req.config)};
  const TournamentBatch batch(req);
  std::vector<std::string> names;
  for (const auto& e : batch.entrants()) names.push_back(e.name);
  const std::string k = kPushKey;
  EXPECT_EQ(names, (std::vector<std::string>{"thesis2013[" + k + "=0.25]", "thesis2013[" + k + "=2]",
                                             "push_averse[" + k + "=0.25]", "push_averse[" + k + "=2]"}));
  EXPECT_EQ(batch.pieces(), 4 * 3);
  for (const auto& e : batch.entrants()) {
    const double want = e.name.find("=0.25]") != std::string::npos ? 0.25 : 2.0;
    EXPECT_DOUBLE_EQ(e.team.config.number(kPushKey), want) << e.name;
    EXPECT_EQ(e.vary, (json{{k, want}})) << e.name;
    // The team's own other values stay: push_averse's pass weight 1.2, thesis2013's 1.0.
    EXPECT_DOUBLE_EQ(e.team.config.number("agents.skill_selector.weights.pass"),
                     e.name.rfind("push_averse", 0) == 0 ? 1.2 : 1.0);
  }
  // In every game, each side plays with its own variant's value, not the opponent's.
  for (std::int64_t p = 0; p < batch.pieces(); ++p) {
    const ResolvedMatch m = batch.match_params(p);
    const auto [home, away] = batch.teams_of(p);
    const auto weight = [&](const agents::AgentParams& a) {
      return a.skill_selector.weights[static_cast<std::size_t>(agents::Skill::Push)];
    };
    EXPECT_DOUBLE_EQ(weight(m.home), batch.entrants()[static_cast<std::size_t>(home)].team.config.number(kPushKey));
    EXPECT_DOUBLE_EQ(weight(m.away), batch.entrants()[static_cast<std::size_t>(away)].team.config.number(kPushKey));
  }
}

TEST(Tournament, AVariedGridOfOneTeamPlaysItself) {
  TournamentRequest req = small_request();
  req.teams = {"thesis2013"};
  req.vary = {parse_vary(std::string(kPushKey) + "=0.5,1", req.config),
              parse_vary("agents.model.impact=thesis,rigid", req.config)};
  const TournamentBatch batch(req);
  ASSERT_EQ(batch.entrants().size(), 4u);
  EXPECT_EQ(batch.entrants()[1].name, "thesis2013[" + std::string(kPushKey) + "=0.5,agents.model.impact=rigid]");
  EXPECT_EQ(batch.entrants()[1].team.config.text("agents.model.impact"), "rigid");
}

TEST(Tournament, BadInputIsRefusedNamingIt) {
  TournamentRequest req = small_request();
  req.teams = {"thesis2013", "no_such_team"};
  EXPECT_NE(error_of([&] { TournamentBatch b(req); }).find("no_such_team"), std::string::npos);
  req = small_request(0);
  EXPECT_NE(error_of([&] { TournamentBatch b(req); }).find("--games"), std::string::npos);
  req = small_request(-3);
  EXPECT_NE(error_of([&] { TournamentBatch b(req); }).find("--games"), std::string::npos);
  req = small_request();
  req.teams = {"thesis2013"};
  EXPECT_NE(error_of([&] { TournamentBatch b(req); }).find("at least two"), std::string::npos);
  req.teams = {"thesis2013", "thesis2013"};
  EXPECT_NE(error_of([&] { TournamentBatch b(req); }).find("thesis2013"), std::string::npos);
  const Config c = Config::defaults();
  EXPECT_NE(error_of([&] { parse_vary("agents.skill_selector.weights.pushh=1,2", c); }).find("weights.pushh"),
            std::string::npos);
  EXPECT_NE(error_of([&] { parse_vary("ball.bdf=-0.5,-0.7", c); }).find("ball.bdf"), std::string::npos);
  EXPECT_NE(error_of([&] { parse_vary("home.agents.skill_selector.weights.push=1", c); }).find("home."),
            std::string::npos);
  EXPECT_NE(error_of([&] { parse_vary(std::string(kPushKey) + "=1,x", c); }).find(kPushKey), std::string::npos);
  EXPECT_NE(error_of([&] { parse_vary(std::string(kPushKey) + "=1,1.0", c); }).find("twice"), std::string::npos);
  EXPECT_NE(error_of([&] { parse_vary(std::string(kPushKey), c); }).find("--vary"), std::string::npos);
  req = small_request();
  req.resume = true;
  EXPECT_NE(error_of([&] { run_tournament(req); }).find("--ledger"), std::string::npos);
}

}  // namespace
}  // namespace mslsim
