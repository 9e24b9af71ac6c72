// The MSL community's formats on the command line (docs/refbox.md): `kpis` on an mslsim log
// agrees with the tournament's own KPI collector (a second method: the collector watches every
// step of the loop, `kpis` reads the log's events and 20 Hz frames), and `replay` and `kpis`
// read a RefBox zip or refuse one with exit 2 naming the file and entry.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/tools/cli_runner.h"

namespace mslsim::testing {
namespace {

const std::string kExcerpt = std::string(MSLSIM_SOURCE_DIR) +
                             "/tests/matches/data/refbox/2016-07-03_TechUnited-Water_excerpt.zip";

TEST(CliRefbox, KpisOfALogAgreeWithTheTournamentCollector) {
  const std::string dir = tmp_path("refbox_kpis_logs");
  std::filesystem::remove_all(dir);
  std::filesystem::remove(tmp_path("refbox_kpis.sqlite"));
  const CliResult t = run_mslsim(
      "tournament --teams thesis2013,push_averse --games 1 --half-duration 60 --threads 2 --quiet "
      "--ledger " +
      tmp_path("refbox_kpis.sqlite") + " --log-dir " + dir + " --json " +
      tmp_path("refbox_kpis_t.json"));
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
    const CliResult k =
        run_mslsim("kpis " + dir + "/" + entry["file"].get<std::string>() + " --json -");
    ASSERT_EQ(k.exit_code, 0) << k.err;
    const auto kpis = nlohmann::json::parse(k.out);
    EXPECT_EQ(kpis["kind"], "mslsim");
    for (const char* side : {"home", "away"}) {
      const auto& mine = kpis["teams"][side];
      const auto& theirs = game["kpi"][side];
      EXPECT_EQ(mine["name"], game[side]);
      EXPECT_EQ(mine["goals"], game[std::string(side) + "_goals"]);
      for (const char* key : {"shots", "shots_on_target", "passes", "passes_completed", "pushes",
                              "pushes_scored", "fouls"})
        EXPECT_EQ(mine[key], theirs[key]) << side << " " << key;
      for (auto it = theirs["set_pieces"].begin(); it != theirs["set_pieces"].end(); ++it)
        EXPECT_EQ(mine["set_pieces"][it.key()], it.value()) << side << " " << it.key();
      // Possession in 50 ms frames against 10 ms steps; paths through 20 Hz frames are a
      // little shorter than through every step.
      EXPECT_NEAR(mine["possession_s"].get<double>(), theirs["possession_s"].get<double>(), 0.5)
          << side;
      EXPECT_NEAR(mine["distance_m"].get<double>(), theirs["distance_m"].get<double>(),
                  0.01 * theirs["distance_m"].get<double>())
          << side;
      EXPECT_LE(mine["distance_m"].get<double>(), theirs["distance_m"].get<double>() + 1e-6)
          << side;
    }
    EXPECT_FALSE(
        kpis["missing"].empty());  // the log holds no beliefs: the world-model error is missing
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
  const std::string cmd =
      "python3 -c \"import zipfile; z=zipfile.ZipFile('" + zip +
      "','w'); z.writestr('s.A.msl','[]'); z.writestr('s.B.msl','not json'); z.close()\"";
  if (std::system(cmd.c_str()) != 0) GTEST_SKIP() << "python3 not available";
  for (const std::string& command :
       {"replay " + zip + " -o " + tmp_path("refbox_bad.html"), "kpis " + zip}) {
    const CliResult r = run_mslsim(command);
    EXPECT_EQ(r.exit_code, 2) << command;
    EXPECT_NE(r.err.find(zip), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("entry 's.B.msl': not JSON"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(tmp_path("refbox_bad.html")));
  const std::string no_b = tmp_path("refbox_no_b.zip");
  ASSERT_EQ(std::system(("python3 -c \"import zipfile; z=zipfile.ZipFile('" + no_b +
                         "','w'); z.writestr('s.A.msl','[]'); z.close()\"")
                            .c_str()),
            0);
  const CliResult r = run_mslsim("kpis " + no_b);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no .B.msl entry"), std::string::npos) << r.err;
}

// The reader is the guarded one (matches/config/guarded_json.h): an entry nested deeper than its
// limit, one with a key twice and one with a number past a double are exit 2 naming the zip and
// the entry, while a real file's extra fields and nulls still read (the excerpt, above).
TEST(CliRefbox, RefusesADeepADuplicateKeyAndAnOverflowingEntryNamingTheZipAndEntry) {
  const struct {
    std::string name, b_entry, why;
  } cases[] = {
      {"deep", "'[' + '{\\\"worldstate\\\":' * 300 + '1' + '}' * 300 + ']'",
       "nested deeper than 256"},
      {"duplicate", "'[{\\\"timestamp\\\":1,\\\"timestamp\\\":2}]'", "duplicate key 'timestamp'"},
      {"overflow", "'[{\\\"timestamp\\\":1e309}]'", "does not fit a double"}};
  for (const auto& c : cases) {
    const std::string zip = tmp_path("refbox_" + c.name + ".zip");
    const std::string cmd = "python3 -c \"import zipfile; z=zipfile.ZipFile('" + zip +
                            "','w'); z.writestr('s.A.msl','[]'); z.writestr('s.B.msl'," +
                            c.b_entry + "); z.close()\"";
    if (std::system(cmd.c_str()) != 0) GTEST_SKIP() << "python3 not available";
    const CliResult r = run_mslsim("kpis " + zip);
    EXPECT_EQ(r.exit_code, 2) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find("zip file '" + zip + "' entry 's.B.msl': "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.why), std::string::npos) << r.err;
  }
}

// Round trip: a match exported as it is played, read back, has the match's goals and set pieces;
// its worldstates carry every field of the RefBox's worldstate and say they are beliefs.
TEST(CliRefbox, RoundTripKeepsGoalsAndSetPieces) {
  const std::string log = tmp_path("refbox_rt.jsonl"), zip = tmp_path("refbox_rt.zip"),
                    res = tmp_path("refbox_rt.json");
  const CliResult m = run_mslsim("match --half-duration 60 --seed 11 --quiet --log " + log +
                                 " --refbox-log " + zip + " --json " + res);
  ASSERT_EQ(m.exit_code, 0) << m.err;
  const auto match = nlohmann::json::parse(slurp(res));
  const CliResult kz = run_mslsim("kpis " + zip + " --json -"),
                  kl = run_mslsim("kpis " + log + " --json -");
  ASSERT_EQ(kz.exit_code, 0) << kz.err;
  ASSERT_EQ(kl.exit_code, 0) << kl.err;
  const auto z = nlohmann::json::parse(kz.out), l = nlohmann::json::parse(kl.out);
  EXPECT_EQ(z["kind"], "refbox");
  for (const char* side : {"home", "away"}) {
    EXPECT_EQ(z["teams"][side]["goals"], match["score"][side]) << side;
    EXPECT_EQ(z["teams"][side]["name"], match[side]) << side;
    EXPECT_EQ(z["teams"][side]["set_pieces"], l["teams"][side]["set_pieces"]) << side;
  }
  EXPECT_EQ(z["set_pieces"], l["set_pieces"]);
  EXPECT_EQ(z["starts"], l["starts"]);
  EXPECT_EQ(z["stoppages"]["count"], l["stoppages"]["count"]);
  EXPECT_NEAR(z["halves_s"].get<double>(), 120.0, 1e-6);
  EXPECT_NEAR(z["in_play_s"].get<double>(), l["in_play_s"].get<double>(), 1e-6);
  // The worldstates, read as Python's zipfile reads them (the community's reader does).
  const std::string check = tmp_path("refbox_rt_check.txt");
  const std::string py =
      "import json,sys,zipfile\n"
      "z=zipfile.ZipFile(sys.argv[1]); names=z.namelist(); out=open(sys.argv[2],'w')\n"
      "a=json.loads(z.read([n for n in names if n.endswith('.A.msl')][0]))\n"
      "need={'type','teamName','intention','robots','balls','obstacles','ageMs'}\n"
      "rneed={'id','pose','targetPose','velocity','intention','batteryLevel','ballEngaged'}\n"
      "ok=all(need<=set(e['worldstate']) and all(rneed<=set(r) for r in e['worldstate']['robots']) "
      "for e in a)\n"
      "ts=[e['timestamp'] for e in a]; gaps=sorted(b-c for b,c in zip(ts[1:],ts))\n"
      "out.write('%d %d %d %s "
      "%s\\n'%(len(names),len(a),int(ok),a[0]['mslsim']['worldstate'],gaps[len(gaps)//2]))\n";
  { std::ofstream(tmp_path("refbox_rt_check.py")) << py; }
  if (std::system(
          ("python3 " + tmp_path("refbox_rt_check.py") + " " + zip + " " + check).c_str()) != 0)
    GTEST_SKIP() << "no python3";
  std::istringstream in(slurp(check));
  int entries = 0, samples = 0, ok = 0;
  std::string source;
  int gap = 0;
  in >> entries >> samples >> ok >> source >> gap;
  EXPECT_EQ(entries, 3);
  EXPECT_GE(samples, 10 * 120);  // 10 Hz over the two halves and the break
  EXPECT_EQ(ok, 1);
  EXPECT_EQ(source, "belief");
  EXPECT_EQ(gap, 100);  // ms: 10 Hz
  // The world-model error: the beliefs against the log's truth. The robots' own poses are
  // believed to within centimetres (odometry and vision noise), the ball to decimetres (seen
  // from afar, rolling, occluded); both errors are positive.
  const CliResult w = run_mslsim("kpis " + log + " --beliefs " + zip + " --json -");
  ASSERT_EQ(w.exit_code, 0) << w.err;
  const auto wj = nlohmann::json::parse(w.out);
  for (const char* side : {"home", "away"}) {
    const auto& e = wj["world_model_error"][side];
    EXPECT_GT(e["robots_m"]["samples"].get<int>(), 1000) << side;
    EXPECT_GT(e["robots_m"]["mean"].get<double>(), 0.0) << side;
    EXPECT_LT(e["robots_m"]["mean"].get<double>(), 0.2) << side;
    EXPECT_GT(e["ball_m"]["mean"].get<double>(), e["robots_m"]["mean"].get<double>()) << side;
    EXPECT_LT(e["ball_m"]["mean"].get<double>(), 2.0) << side;
  }
  EXPECT_TRUE(wj["missing"].empty());
  // The same log exported afterwards: the truth, said so.
  const std::string zip2 = tmp_path("refbox_rt_truth.zip");
  const CliResult e = run_mslsim("export refbox " + log + " -o " + zip2 + " --rate 20");
  ASSERT_EQ(e.exit_code, 0) << e.err;
  EXPECT_NE(e.err.find("the worldstates are the truth"), std::string::npos);
  const CliResult k2 = run_mslsim("kpis " + zip2 + " --json -");
  const auto t = nlohmann::json::parse(k2.out);
  for (const char* side : {"home", "away"}) {
    EXPECT_EQ(t["teams"][side]["goals"], match["score"][side]);
    // The truth at 20 Hz is the log's own frames: the same paths as the log gives.
    EXPECT_NEAR(t["teams"][side]["distance_m"].get<double>(),
                l["teams"][side]["distance_m"].get<double>(), 0.5)
        << side;
  }
}

TEST(CliRefbox, TournamentWritesARefboxLogPerGame) {
  const std::string dir = tmp_path("refbox_tournament");
  std::filesystem::remove_all(dir);
  std::filesystem::remove(tmp_path("refbox_tournament.sqlite"));
  const CliResult t = run_mslsim(
      "tournament --teams thesis2013,push_averse --games 1 --half-duration 30 --threads 2 --quiet "
      "--ledger " +
      tmp_path("refbox_tournament.sqlite") + " --refbox-log-dir " + dir + " --json " +
      tmp_path("refbox_tournament.json"));
  ASSERT_EQ(t.exit_code, 0) << t.err;
  const auto result = nlohmann::json::parse(slurp(tmp_path("refbox_tournament.json")));
  ASSERT_EQ(result["game_results"].size(), 2U);
  for (const auto& g : result["game_results"]) {
    const std::string zip = dir + "/game_0_" + g["home"].get<std::string>() + "_vs_" +
                            g["away"].get<std::string>() + ".zip";
    const CliResult k = run_mslsim("kpis " + zip + " --json -");
    ASSERT_EQ(k.exit_code, 0) << k.err;
    const auto kpis = nlohmann::json::parse(k.out);
    EXPECT_EQ(kpis["teams"]["home"]["name"], g["home"]);
    EXPECT_EQ(kpis["teams"]["home"]["goals"], g["home_goals"]);
    EXPECT_EQ(kpis["teams"]["away"]["goals"], g["away_goals"]);
    EXPECT_EQ(kpis["teams"]["home"]["set_pieces"]["kickoff"],
              g["kpi"]["home"]["set_pieces"]["kickoff"]);
  }
}

}  // namespace
}  // namespace mslsim::testing
