// The MSL community's formats on the command line (docs/refbox.md): `kpis` on an mslsim log
// agrees with the tournament's own KPI collector (a second method: the collector watches every
// step of the loop, `kpis` reads the log's events and 20 Hz frames), and `replay` and `kpis`
// read a RefBox zip or refuse one with exit 2 naming the file and entry.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/tools/cli_runner.h"

namespace mslsim::testing {
namespace {

const std::string kExcerpt = std::string(MSLSIM_SOURCE_DIR) + "/tests/matches/data/refbox/2016-07-03_TechUnited-Water_excerpt.zip";

TEST(CliRefbox, KpisOfALogAgreeWithTheTournamentCollector) {
  const std::string dir = tmp_path("refbox_kpis_logs");
  std::filesystem::remove_all(dir);
  std::filesystem::remove(tmp_path("refbox_kpis.sqlite"));
  const CliResult t = run_mslsim("tournament --teams thesis2013,push_averse --games 1 --half-duration 60 --threads 2 --quiet --ledger " +
                                 tmp_path("refbox_kpis.sqlite") + " --log-dir " + dir + " --json " + tmp_path("refbox_kpis_t.json"));
  ASSERT_EQ(t.exit_code, 0) << t.err;
  const auto result = nlohmann::json::parse(slurp(tmp_path("refbox_kpis_t.json")));
  std::ifstream index(dir + "/index.jsonl");
  std::string line;
  int checked = 0;
  while (std::getline(index, line)) {
    const auto entry = nlohmann::json::parse(line);
    nlohmann::json game;
    for (const auto& g : result["game_results"])
      if (g["home"] == entry["home"] && g["away"] == entry["away"]) game = g;
    ASSERT_TRUE(game.is_object());
    const CliResult k = run_mslsim("kpis " + dir + "/" + entry["file"].get<std::string>() + " --json -");
    ASSERT_EQ(k.exit_code, 0) << k.err;
    const auto kpis = nlohmann::json::parse(k.out);
    EXPECT_EQ(kpis["kind"], "mslsim");
    for (const char* side : {"home", "away"}) {
      const auto& mine = kpis["teams"][side];
      const auto& theirs = game["kpi"][side];
      EXPECT_EQ(mine["name"], game[side]);
      EXPECT_EQ(mine["goals"], game[std::string(side) + "_goals"]);
      for (const char* key : {"shots", "shots_on_target", "passes", "passes_completed", "pushes", "pushes_scored", "fouls"})
        EXPECT_EQ(mine[key], theirs[key]) << side << " " << key;
      for (auto it = theirs["set_pieces"].begin(); it != theirs["set_pieces"].end(); ++it)
        EXPECT_EQ(mine["set_pieces"][it.key()], it.value()) << side << " " << it.key();
      // Possession in 50 ms frames against 10 ms steps; paths through 20 Hz frames are a
      // little shorter than through every step.
      EXPECT_NEAR(mine["possession_s"].get<double>(), theirs["possession_s"].get<double>(), 0.5) << side;
      EXPECT_NEAR(mine["distance_m"].get<double>(), theirs["distance_m"].get<double>(), 0.01 * theirs["distance_m"].get<double>()) << side;
      EXPECT_LE(mine["distance_m"].get<double>(), theirs["distance_m"].get<double>() + 1e-6) << side;
    }
    EXPECT_FALSE(kpis["missing"].empty());  // the log holds no beliefs: the world-model error is missing
    ++checked;
  }
  EXPECT_EQ(checked, 2);
}

TEST(CliRefbox, ReplaysAndMeasuresTheRealExcerpt) {
  const CliResult r = run_mslsim("replay " + kExcerpt + " -o " + tmp_path("refbox_excerpt.html"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string page = slurp(tmp_path("refbox_excerpt.html"));
  EXPECT_NE(page.find("\"ball_views\""), std::string::npos);
  EXPECT_NE(page.find("Tech Uni"), std::string::npos);
  const CliResult k = run_mslsim("kpis " + kExcerpt + " --json -");
  ASSERT_EQ(k.exit_code, 0) << k.err;
  const auto kpis = nlohmann::json::parse(k.out);
  EXPECT_EQ(kpis["kind"], "refbox");
  EXPECT_EQ(kpis["teams"]["away"]["name"], "Water");
  EXPECT_NE(k.err.find("Tech Uni (home)"), std::string::npos);
}

TEST(CliRefbox, RefusesAnUnreadableZipNamingTheFileAndEntry) {
  // A zip whose B entry is not JSON: written by the reader's own library would beg the
  // question, so the bytes come from Python's zipfile when present, else the test skips.
  const std::string zip = tmp_path("refbox_bad.zip");
  const std::string cmd = "python3 -c \"import zipfile; z=zipfile.ZipFile('" + zip +
                          "','w'); z.writestr('s.A.msl','[]'); z.writestr('s.B.msl','not json'); z.close()\"";
  if (std::system(cmd.c_str()) != 0) GTEST_SKIP() << "python3 not available";
  for (const std::string& command : {"replay " + zip + " -o " + tmp_path("refbox_bad.html"), "kpis " + zip}) {
    const CliResult r = run_mslsim(command);
    EXPECT_EQ(r.exit_code, 2) << command;
    EXPECT_NE(r.err.find(zip), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("entry 's.B.msl': not JSON"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(tmp_path("refbox_bad.html")));
  const std::string no_b = tmp_path("refbox_no_b.zip");
  ASSERT_EQ(std::system(("python3 -c \"import zipfile; z=zipfile.ZipFile('" + no_b + "','w'); z.writestr('s.A.msl','[]'); z.close()\"").c_str()), 0);
  const CliResult r = run_mslsim("kpis " + no_b);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no .B.msl entry"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace mslsim::testing
