// The tournament (matches/tournament/tournament.h): seeds shared by both orders of a pairing and
// each game the `mslsim match` of its seed; the same result whatever the thread count and however
// often it was stopped and resumed, with a ledger or without; --vary's names and scoping; the teams
// block of main's teams (origin, extends, config_hash) for every entrant; bad input refused with
// its name.
#include <algorithm>
#include <atomic>
#include <filesystem>
#include <set>

#include <gtest/gtest.h>

#include "matches/batch/batch.h"
#include "matches/match/match_runner.h"
#include "matches/config/team_file.h"
#include "matches/tournament/tournament.h"
#include "matches/tournament/tournament_ledger.h"
#include "matches/tournament/tournament_standings.h"
#include "tools/grid_options.h"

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

GridParam vary(const std::string& text) { return tools::parse_grid_param(text, "--vary"); }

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
        EXPECT_TRUE(seen.insert(s).second)
            << "seed repeated: " << master << " " << k << " " << a << b;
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
    games.insert({r["game"].get<std::int64_t>(), r["home"].get<std::string>(),
                  r["away"].get<std::string>()});
    // std::minmax returns references: to named strings, not to temporaries.
    const std::string home = r["home"].get<std::string>(), away = r["away"].get<std::string>();
    const auto& [lo, hi] = std::minmax(home, away);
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
  req.vary = {vary("agents.skill_selector.weights.push=0.25,1")};  // 6 teams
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
    const json m =
        play_match({req.config, g["seed"].get<std::uint64_t>(), g["home"].get<std::string>(),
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
    hooks.finished = [&](std::int64_t i, const json& r) {
      kept[i] = json::parse(r.dump());
    };  // a round trip as text
    const BatchOutcome part = run_batch(
        batch.pieces(), [&](std::int64_t i) { return batch.play(i); }, 1, {}, hooks);
    EXPECT_FALSE(part.complete);
    EXPECT_EQ(static_cast<int>(kept.size()), stop_after);
    const json partial = batch.result(part.records);
    EXPECT_FALSE(partial["complete"].get<bool>());
    EXPECT_EQ(partial["games_played"], stop_after);
    const BatchOutcome rest = run_batch(
        batch.pieces(), [&](std::int64_t i) { return batch.play(i); }, 2, kept);
    EXPECT_EQ(rest.played, batch.pieces() - stop_after);
    EXPECT_EQ(without_timing(batch.result(rest.records)), without_timing(whole))
        << "stopped after " << stop_after;
  }
}

TEST(Tournament, ALedgerStoppedAndResumedEqualsUninterrupted) {
  const TournamentRequest req = small_request();
  const json whole = run_tournament(req);
  for (int stop_after : {0, 4}) {
    const std::string path = std::string(MSLSIM_TEST_TMPDIR) + "/tournament_resume_" +
                             std::to_string(stop_after) + ".sqlite";
    for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path + suffix);
    std::atomic<int> asked{0};
    const LedgerOptions first{path, false, [&] { return asked++ >= stop_after; }};
    try {
      run_tournament(req, &first);
      ADD_FAILURE() << "the stop was not honoured";
    } catch (const BatchStopped& e) {
      EXPECT_EQ(e.recorded, stop_after);
      EXPECT_EQ(e.total, 6);
    }
    TournamentRequest again = req;
    again.threads = 2;
    const LedgerOptions resume{path, true, nullptr};
    const json resumed = run_tournament(again, &resume);
    EXPECT_EQ(resumed["timing"]["pieces_from_ledger"], stop_after);
    EXPECT_EQ(without_timing(resumed), without_timing(whole)) << "stopped after " << stop_after;
    // `mslsim standings` recomputes the same table from the ledger's games table.
    std::vector<std::string> names;
    for (const auto& t : whole["teams"]) names.push_back(t["name"]);
    const json from_table = tournament_standings(names, read_ledger_games(path), 1.0);
    for (const char* block : {"standings", "pairings", "kpis"})
      EXPECT_EQ(from_table[block], whole[block]) << block;
    // The ledger's identity names every entrant as the result does, and a finished ledger gives
    // its stored result.
    EXPECT_EQ(read_ledger(path).identity["teams"], whole["teams"]);
    EXPECT_EQ(run_tournament(req, &resume), resumed);
  }
}

TEST(Tournament, EveryEntrantCarriesTheTeamsBlockOfItsTeam) {
  TournamentRequest req = small_request();
  req.teams = {"thesis2013", "push_averse"};
  req.vary = {vary(std::string(kPushKey) + "=0.25,2")};
  const TournamentBatch batch(req);
  const json r = batch.result({});
  ASSERT_EQ(r["teams"].size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    const json& t = r["teams"][i];
    const TeamSpec plain = load_team(i < 2 ? "thesis2013" : "push_averse", req.config);
    // Name, origin and extends as main's teams block; its config_hash that of the variant's own
    // resolved agents.* (the push weight differs), so the two variants of a team differ.
    EXPECT_EQ(t["name"], batch.entrants()[i].name);
    EXPECT_EQ(t["origin"], plain.origin);
    EXPECT_EQ(t["extends"], json(plain.extends));
    EXPECT_EQ(t["vary"], (json{{kPushKey, i % 2 ? 2.0 : 0.25}}));
    EXPECT_NE(t["config_hash"], team_config_hash(plain));
    EXPECT_EQ(t["config_hash"], team_config_hash(batch.entrants()[i].team));
  }
  EXPECT_EQ(r["teams"][2]["extends"], json({"thesis2013"})) << "push_averse extends thesis2013";
  EXPECT_NE(r["teams"][0]["config_hash"], r["teams"][1]["config_hash"]);
  // The run's hash covers every entrant's agents.*: another grid value is another hash; a
  // display-only key is not in it.
  TournamentRequest other = req;
  other.vary = {vary(std::string(kPushKey) + "=0.25,3")};
  EXPECT_NE(TournamentBatch(other).config_hash(), batch.config_hash());
  TournamentRequest display = req;
  display.config.set_value("corner.progress_interval", 7.0, "test");
  EXPECT_EQ(TournamentBatch(display).config_hash(), batch.config_hash());
  // A game's log header names both sides as main's teams block.
  TournamentRequest logged = req;
  logged.log_dir = std::string(MSLSIM_TEST_TMPDIR) + "/tournament_logs";
  const TournamentBatch with_logs(logged);
  with_logs.play(0);
  const MatchLog log =
      read_match_log((std::filesystem::path(*logged.log_dir) / with_logs.log_file(0)).string());
  const auto [h, a] = with_logs.teams_of(0);
  EXPECT_EQ(log.header["teams"]["home"],
            team_json(with_logs.entrants()[static_cast<std::size_t>(h)].team));
  EXPECT_EQ(log.header["teams"]["away"],
            team_json(with_logs.entrants()[static_cast<std::size_t>(a)].team));
}

TEST(Tournament, VariantsAreNamedAndScopedToTheirOwnTeam) {
  TournamentRequest req = small_request();
  req.teams = {"thesis2013", "push_averse"};
  req.vary = {vary(std::string(kPushKey) + "=0.25,2")};
  const TournamentBatch batch(req);
  std::vector<std::string> names;
  for (const auto& e : batch.entrants()) names.push_back(e.name);
  const std::string k = kPushKey;
  EXPECT_EQ(names,
            (std::vector<std::string>{"thesis2013[" + k + "=0.25]", "thesis2013[" + k + "=2]",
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
    EXPECT_DOUBLE_EQ(weight(m.home),
                     batch.entrants()[static_cast<std::size_t>(home)].team.config.number(kPushKey));
    EXPECT_DOUBLE_EQ(weight(m.away),
                     batch.entrants()[static_cast<std::size_t>(away)].team.config.number(kPushKey));
  }
}

TEST(Tournament, AVariedGridOfOneTeamPlaysItself) {
  TournamentRequest req = small_request();
  req.teams = {"thesis2013"};
  req.vary = {vary(std::string(kPushKey) + "=0.5,1"), vary("agents.model.impact=thesis,rigid")};
  const TournamentBatch batch(req);
  ASSERT_EQ(batch.entrants().size(), 4u);
  EXPECT_EQ(batch.entrants()[1].name,
            "thesis2013[" + std::string(kPushKey) + "=0.5,agents.model.impact=rigid]");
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
  // --vary: parsed as sweep --param is (unknown keys, bad values), then checked for a tournament.
  const auto refused = [&](const std::string& text) {
    return error_of([&] {
      TournamentRequest r = small_request();
      r.vary = {vary(text)};
      TournamentBatch b(r);
    });
  };
  EXPECT_NE(refused("agents.skill_selector.weights.pushh=1,2").find("weights.pushh"),
            std::string::npos);
  EXPECT_NE(refused("ball.bdf=-0.5,-0.7").find("ball.bdf"), std::string::npos);
  EXPECT_NE(refused("ball.bdf=-0.5,-0.7").find("not a team's key"), std::string::npos);
  EXPECT_NE(refused("home.agents.skill_selector.weights.push=1").find("home."), std::string::npos);
  EXPECT_NE(refused("home.agents.skill_selector.weights.push=1").find("both home and away"),
            std::string::npos);
  EXPECT_NE(refused(std::string(kPushKey) + "=1,x").find(kPushKey), std::string::npos);
  EXPECT_NE(refused(std::string(kPushKey) + "=1,1.0").find("twice"), std::string::npos);
  EXPECT_NE(refused(std::string(kPushKey)).find("--vary"), std::string::npos);
  req = small_request();
  req.vary = {vary(std::string(kPushKey) + "=1,2"), vary(std::string(kPushKey) + "=3")};
  EXPECT_NE(error_of([&] { TournamentBatch b(req); }).find("twice"), std::string::npos);
  // One side's values have no team in a round robin (every team plays both sides).
  req = small_request();
  req.config.set("away.agents.skill_selector.weights.push=2");
  const std::string side = error_of([&] { TournamentBatch b(req); });
  EXPECT_NE(side.find("away.agents.skill_selector.weights.push"), std::string::npos) << side;
  EXPECT_NE(side.find("both home and away"), std::string::npos) << side;
}

}  // namespace
}  // namespace mslsim
