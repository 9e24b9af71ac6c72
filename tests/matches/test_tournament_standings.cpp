// Standings from game records (matches/tournament/tournament_standings.h) against a small
// tournament worked by hand, and the ledger's games table read back
// (matches/tournament/tournament_ledger.h), also while a writer holds it open.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include <gtest/gtest.h>
#include <sqlite3.h>

#include "matches/config/config.h"
#include "matches/tournament/rating.h"
#include "matches/tournament/tournament_ledger.h"
#include "matches/tournament/tournament_standings.h"

namespace mslsim {
namespace {

using nlohmann::json;

json game(const std::string& home, const std::string& away, int k, int hg, int ag,
          int home_shots = 0, double home_possession = 0.0, double away_possession = 0.0) {
  const auto side = [](int shots, double possession, int corners) {
    return json{
        {"shots", shots}, {"possession_s", possession}, {"set_pieces", {{"corner", corners}}}};
  };
  return {
      {"home", home},
      {"away", away},
      {"game", k},
      {"seed", 100 + k},
      {"home_goals", hg},
      {"away_goals", ag},
      {"kpi",
       {{"home", side(home_shots, home_possession, 1)}, {"away", side(0, away_possession, 2)}}}};
}

// Three teams, both orders once each:
//   A-B 2-0, B-A 1-1, A-C 0-1, C-A 0-3, B-C 2-2, C-B 1-0
// A: W2 D1 L1, goals 6:2, 7 points, score 2.5; C: W2 D1 L1, 4:5, 7 points, score 2.5;
// B: W0 D2 L2, 3:6, 2 points, score 1.
std::vector<json> hand_games() {
  return {game("A", "B", 0, 2, 0, 5, 30, 10), game("B", "A", 0, 1, 1, 3, 20, 20),
          game("A", "C", 0, 0, 1, 4, 10, 30), game("C", "A", 0, 0, 3, 2, 5, 15),
          game("B", "C", 0, 2, 2, 1, 25, 25), game("C", "B", 0, 1, 0, 6, 40, 0)};
}

const json& row_of(const json& standings, const std::string& team) {
  for (const auto& s : standings)
    if (s["team"] == team) return s;
  throw std::runtime_error("no " + team);
}

TEST(TournamentStandings, HandWorkedTable) {
  const json r = tournament_standings({"C", "A", "B"}, hand_games(), 1.0);
  const json& st = r["standings"];
  ASSERT_EQ(st.size(), 3u);
  // A and C score alike (a balanced round robin: equal ratings); A first on goal difference.
  EXPECT_EQ(st[0]["team"], "A");
  EXPECT_EQ(st[1]["team"], "C");
  EXPECT_EQ(st[2]["team"], "B");
  const json& a = row_of(st, "A");
  EXPECT_EQ(a["played"], 4);
  EXPECT_EQ(a["won"], 2);
  EXPECT_EQ(a["drawn"], 1);
  EXPECT_EQ(a["lost"], 1);
  EXPECT_EQ(a["goals_for"], 6);
  EXPECT_EQ(a["goals_against"], 2);
  EXPECT_EQ(a["points"], 7);
  const json& b = row_of(st, "B");
  EXPECT_EQ(b["won"], 0);
  EXPECT_EQ(b["drawn"], 2);
  EXPECT_EQ(b["lost"], 2);
  EXPECT_EQ(b["goals_for"], 3);
  EXPECT_EQ(b["goals_against"], 6);
  EXPECT_EQ(b["points"], 2);
  const json& c = row_of(st, "C");
  EXPECT_EQ(c["goals_for"], 4);
  EXPECT_EQ(c["goals_against"], 5);
  EXPECT_EQ(c["points"], 7);
  EXPECT_NEAR(a["rating"].get<double>(), c["rating"].get<double>(), 1e-10);
  EXPECT_GT(a["rating"].get<double>(), b["rating"].get<double>());
  EXPECT_EQ(r["games_played"], 6);
}

TEST(TournamentStandings, RatingsAreTheBradleyTerryFitOfThePairScores) {
  // Pair scores by hand (sorted A, B, C): A-B 1.5 of 2, A-C 1 of 2, B-C 0.5 of 2.
  const BradleyTerryFit fit =
      fit_bradley_terry(3, {{0, 1, 1.5, 2}, {0, 2, 1.0, 2}, {1, 2, 0.5, 2}}, 1.0);
  const json r = tournament_standings({"A", "B", "C"}, hand_games(), 1.0);
  const char* names[] = {"A", "B", "C"};
  for (int i = 0; i < 3; ++i) {
    const json& s = row_of(r["standings"], names[i]);
    EXPECT_NEAR(s["rating"].get<double>(), fit.theta(i), 1e-12);
    EXPECT_NEAR(s["rating_ci"][0].get<double>(), fit.lo(i), 1e-12);
    EXPECT_NEAR(s["rating_ci"][1].get<double>(), fit.hi(i), 1e-12);
  }
  EXPECT_EQ(r["rating"]["prior_draws"], 1.0);
}

TEST(TournamentStandings, PairingsWithTheirStudentIntervals) {
  const json r = tournament_standings({"A", "B", "C"}, hand_games(), 1.0);
  ASSERT_EQ(r["pairings"].size(), 3u);
  // A-B: differences +2, 0: mean 1, s = sqrt(2), se = 1, t(1) = 12.7062.
  const json& ab = r["pairings"][0];
  EXPECT_EQ(ab["a"], "A");
  EXPECT_EQ(ab["b"], "B");
  EXPECT_EQ(ab["games"], 2);
  EXPECT_EQ(ab["a_wins"], 1);
  EXPECT_EQ(ab["draws"], 1);
  EXPECT_EQ(ab["b_wins"], 0);
  EXPECT_EQ(ab["a_goals"], 3);
  EXPECT_EQ(ab["b_goals"], 1);
  EXPECT_NEAR(ab["mean_goal_difference"].get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(ab["ci95"][0].get<double>(), 1.0 - 12.7062047, 1e-6);
  EXPECT_NEAR(ab["ci95"][1].get<double>(), 1.0 + 12.7062047, 1e-6);
  // A-C: -1, +3: mean 1, s = 2 sqrt(2), se = 2.
  const json& ac = r["pairings"][1];
  EXPECT_EQ(ac["b"], "C");
  EXPECT_NEAR(ac["mean_goal_difference"].get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(ac["ci95"][1].get<double>(), 1.0 + 2 * 12.7062047, 1e-6);
  // B-C: 0, -1: mean -0.5, s = sqrt(0.5), se = 0.5.
  const json& bc = r["pairings"][2];
  EXPECT_EQ(bc["a_wins"], 0);
  EXPECT_EQ(bc["draws"], 1);
  EXPECT_EQ(bc["b_wins"], 1);
  EXPECT_NEAR(bc["mean_goal_difference"].get<double>(), -0.5, 1e-12);
  EXPECT_NEAR(bc["ci95"][0].get<double>(), -0.5 - 0.5 * 12.7062047, 1e-6);
}

TEST(TournamentStandings, OneGameHasNoIntervalAndFailedGamesDoNotCount) {
  std::vector<json> games = {game("A", "B", 0, 1, 0)};
  games.push_back({{"home", "B"}, {"away", "A"}, {"game", 0}, {"seed", 5}, {"failure", "boom"}});
  const json r = tournament_standings({"A", "B"}, games, 1.0);
  EXPECT_EQ(r["games_played"], 1);
  EXPECT_EQ(r["games_failed"], 1);
  EXPECT_TRUE(r["pairings"][0]["ci95"].is_null());
  EXPECT_EQ(row_of(r["standings"], "A")["played"], 1);
}

TEST(TournamentStandings, KpisAreSummedAndPossessionIsAShareOfBothSides) {
  const json r = tournament_standings({"A", "B", "C"}, hand_games(), 1.0);
  // A: home shots 5 (vs B) + 4 (vs C), away 0 + 0; corners 1 + 1 at home, 2 + 2 away.
  EXPECT_EQ(r["kpis"]["A"]["shots"], 9);
  EXPECT_EQ(r["kpis"]["A"]["set_pieces"]["corner"], 6);
  // A's possession 30 + 20 + 10 + 15 = 75 of both sides' 40 + 40 + 40 + 20 = 140.
  EXPECT_NEAR(r["kpis"]["A"]["possession_s"].get<double>(), 75.0, 1e-12);
  EXPECT_NEAR(r["kpis"]["A"]["possession_share"].get<double>(), 75.0 / 140.0, 1e-12);
}

TEST(TournamentStandings, TheSameWhateverTheRecordsOrder) {
  std::vector<json> games = hand_games();
  const json first = tournament_standings({"A", "B", "C"}, games, 1.0);
  std::mt19937 rng(3);
  for (int i = 0; i < 10; ++i) {
    std::shuffle(games.begin(), games.end(), rng);
    EXPECT_EQ(tournament_standings({"B", "C", "A"}, games, 1.0), first);
  }
}

TEST(TournamentStandings, AGameOfAnUnknownTeamIsAnInputError) {
  try {
    tournament_standings({"A", "B"}, {game("A", "Z", 0, 1, 0)}, 1.0);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'Z'"), std::string::npos) << e.what();
  }
}

TEST(TournamentStandings, TheTableShowsEveryTeamAndPairing) {
  const std::string t = standings_table(tournament_standings({"A", "B", "C"}, hand_games(), 1.0));
  EXPECT_NE(t.find("A vs B: 2 games, 1-1-0"), std::string::npos) << t;
  EXPECT_NE(t.find("B vs C"), std::string::npos) << t;
}

// ---- the games table ---------------------------------------------------------------------------

std::string tmp(const std::string& name) {
  const auto p = std::filesystem::path(MSLSIM_TEST_TMPDIR) / name;
  std::filesystem::remove(p);
  std::filesystem::remove(p.string() + "-wal");
  std::filesystem::remove(p.string() + "-shm");
  return p.string();
}

void exec(sqlite3* db, const std::string& sql) {
  char* err = nullptr;
  ASSERT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &err), SQLITE_OK)
      << (err ? err : "") << " in " << sql;
}

// Writes the records as a ledger would: a WAL database with the games table of games_columns().
sqlite3* write_games(const std::string& path, const std::vector<json>& games, bool commit = true) {
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  exec(db, "PRAGMA journal_mode=WAL");
  std::string create = "CREATE TABLE games(", insert = "INSERT INTO games VALUES(";
  for (std::size_t i = 0; i < games_columns().size(); ++i) {
    create += (i ? ", " : "") + games_columns()[i].name + " " + games_columns()[i].sql_type;
    insert += i ? ", ?" : "?";
  }
  exec(db, create + ")");
  exec(db, "BEGIN");
  for (const auto& g : games) {
    sqlite3_stmt* st = nullptr;
    EXPECT_EQ(sqlite3_prepare_v2(db, (insert + ")").c_str(), -1, &st, nullptr), SQLITE_OK);
    for (std::size_t i = 0; i < games_columns().size(); ++i) {
      const json::json_pointer p(games_columns()[i].json_pointer);
      const int at = static_cast<int>(i) + 1;
      if (!g.contains(p))
        sqlite3_bind_null(st, at);
      else if (g[p].is_string())
        sqlite3_bind_text(st, at, g[p].get<std::string>().c_str(), -1, SQLITE_TRANSIENT);
      else if (g[p].is_number_integer())
        sqlite3_bind_int64(st, at, g[p].get<std::int64_t>());
      else
        sqlite3_bind_double(st, at, g[p].get<double>());
    }
    EXPECT_EQ(sqlite3_step(st), SQLITE_DONE);
    sqlite3_finalize(st);
  }
  if (commit) exec(db, "COMMIT");
  return db;
}

TEST(TournamentLedgerReader, ReadsTheGamesTableBackIntoRecords) {
  const std::string path = tmp("standings_read.sqlite");
  const std::vector<json> games = hand_games();
  sqlite3_close(write_games(path, games));
  const std::vector<json> back = read_ledger_games(path);
  ASSERT_EQ(back.size(), games.size());
  EXPECT_EQ(tournament_standings({"A", "B", "C"}, back, 1.0),
            tournament_standings({"A", "B", "C"}, games, 1.0));
  for (const auto& g : back) EXPECT_FALSE(g.contains("failure"));  // NULL columns are left out
}

TEST(TournamentLedgerReader, ReadsWhatIsCommittedWhileAWriterHoldsTheFile) {
  const std::string path = tmp("standings_live.sqlite");
  std::vector<json> games = hand_games();
  sqlite3* writer = write_games(path, {games.begin(), games.begin() + 4});
  // The writer keeps its connection and starts the next transaction without committing it.
  exec(writer, "BEGIN IMMEDIATE");
  exec(writer,
       "INSERT INTO games(home, away, game, seed, home_goals, away_goals) VALUES('B', 'C', 0, 1, "
       "9, 9)");
  const std::vector<json> seen = read_ledger_games(path);
  EXPECT_EQ(seen.size(), 4u);
  exec(writer, "COMMIT");
  EXPECT_EQ(read_ledger_games(path).size(), 5u);
  sqlite3_close(writer);
}

TEST(TournamentLedgerReader, RefusesWhatIsNotATournamentLedgerNamingIt) {
  const auto expect_error = [](const std::string& path, const std::string& what) {
    try {
      read_ledger_games(path);
      FAIL() << "no error for " << path;
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(path), std::string::npos) << m;
      EXPECT_NE(m.find(what), std::string::npos) << m;
    }
  };
  expect_error(tmp("no_such_ledger.sqlite"), "no such file");
  const std::string text = tmp("not_a_ledger.sqlite");
  std::ofstream(text)
      << "this is not SQLite, just text long enough to have a header of some kind..........\n";
  expect_error(text, "ledger");
  const std::string other = tmp("other_tables.sqlite");
  sqlite3* db = nullptr;
  sqlite3_open(other.c_str(), &db);
  exec(db, "CREATE TABLE episodes(x INTEGER)");
  sqlite3_close(db);
  expect_error(other, "no games table");
}

}  // namespace
}  // namespace mslsim
