// Regression matches: fixed-seed matches and corner episodes whose logs are kept as
// hashes in tests/matches/golden/regression_hashes.json, and a small reference corner batch kept
// episode by episode. Each log has two hashes: "header" (line 1: seed, resolved configuration,
// teams, field) and "play" (every later line: frames, events, summary). A restructuring keeps
// every "play" hash; a new configuration key changes only "header". After an intended change,
// re-record them with:
//   MSLSIM_RERECORD_GOLDEN=1 tools/run test -L regression_tests
// and commit the new file together with the change that explains it.
#include <cstdlib>
#include <map>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "matches/corners/corner_benchmark.h"
#include "matches/match/match_runner.h"

namespace mslsim {
namespace {

const std::string kGoldenPath =
    std::string(MSLSIM_SOURCE_DIR) + "/tests/matches/golden/regression_hashes.json";

std::string tmp(const std::string& name) { return std::string(MSLSIM_TEST_TMPDIR) + "/" + name; }

// FNV-1a 64 of a byte range.
std::string fnv1a(std::string_view bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  std::ostringstream o;
  o << std::hex << h;
  return o.str();
}

// {"header": hash of line 1 without the binary's "version" (it names the commit built), "play":
// hash of the rest} of a log file.
nlohmann::json log_hashes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  const std::size_t eol = std::min(
      text.size(), text.find('\n') == std::string::npos ? text.size() : text.find('\n') + 1);
  nlohmann::json header = nlohmann::json::parse(text.substr(0, eol));
  header.erase("version");
  return {{"header", fnv1a(header.dump() + "\n")},
          {"play", fnv1a(std::string_view(text).substr(eol))}};
}

nlohmann::json golden() {
  std::ifstream in(kGoldenPath);
  if (!in) return nlohmann::json::object();
  return nlohmann::json::parse(in);
}

void check_or_record(const std::string& name, const nlohmann::json& value) {
  if (std::getenv("MSLSIM_RERECORD_GOLDEN")) {
    nlohmann::json g = golden();
    g[name] = value;
    std::ofstream(kGoldenPath) << g.dump(2) << "\n";
    GTEST_SKIP() << "re-recorded " << name << " = " << value.dump();
  }
  const nlohmann::json g = golden();
  ASSERT_TRUE(g.contains(name)) << name
                                << " has no golden value: re-record with MSLSIM_RERECORD_GOLDEN=1";
  if (value.is_object() && value.contains("play")) {
    EXPECT_EQ(value["play"], g[name]["play"])
        << name << ": the play changed (frames or events; if intended, re-record)";
    EXPECT_EQ(value["header"], g[name]["header"])
        << name
        << ": the log header changed (a configuration key or a "
           "header field; if intended, re-record)";
  } else {
    EXPECT_EQ(value, g[name]) << name << ": changed (if intended, re-record)";
  }
}

struct MatchCase {
  const char* name;
  const char* home;
  const char* away;
  const char* preset;
  std::uint64_t seed;
};

class RegressionMatch : public ::testing::TestWithParam<MatchCase> {};

TEST_P(RegressionMatch, LogHashIsGoldenAndRepeatable) {
  const MatchCase& c = GetParam();
  Config config = Config::defaults();
  config.set(std::string("field.preset=") + c.preset);
  config.set("referee.half_duration=15");
  nlohmann::json hashes[2];
  for (int run = 0; run < 2; ++run) {
    const std::string log = tmp(std::string(c.name) + "_" + std::to_string(run) + ".log");
    play_match({config, c.seed, c.home, c.away, log});
    hashes[run] = log_hashes(log);
  }
  EXPECT_EQ(hashes[0], hashes[1]) << "the same seed and config must give a byte-identical log";
  check_or_record(c.name, hashes[0]);
}

INSTANTIATE_TEST_SUITE_P(Matches, RegressionMatch,
                         ::testing::Values(MatchCase{"match_thesis_vs_thesis_2024", "thesis2013",
                                                     "thesis2013", "msl2024", 1},
                                           MatchCase{"match_thesis_vs_averse_2016", "thesis2013",
                                                     "push_averse", "msl2016", 2}),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

TEST(RegressionCorners, EpisodeLogsAreGolden) {
  for (auto strategy : {agents::CornerStrategy::Push, agents::CornerStrategy::Handle,
                        agents::CornerStrategy::Auto}) {
    CornerRequest req;
    req.config = Config::defaults();
    req.seed = 7;
    req.log_dir = tmp("regression_corners");
    std::filesystem::create_directories(*req.log_dir);
    play_corner_episode(req, 3, strategy);
    const std::string name = "corner_3_" + std::string(agents::to_string(strategy));
    check_or_record(name, log_hashes(*req.log_dir + "/" + name + ".log"));
  }
}

// A reference batch kept episode by episode: per strategy one letter an episode (g goal,
// s saved, b blocked, i intercepted, o out, t timeout, f failed), auto's choices (P push, p pass,
// - none), and a hash of
// the times to goal, so that a diff of the golden file shows which corners changed.
TEST(RegressionCorners, ReferenceBatchEndsAsRecorded) {
  CornerRequest req;
  req.config = Config::defaults();
  req.seed = 11;
  req.episodes = 24;
  req.threads = 2;
  const nlohmann::json result = run_corners(req);
  nlohmann::json record = nlohmann::json::object();
  std::map<std::string, std::string> outcomes, chosen, times;
  for (const auto& e : result["episode_results"]) {
    const std::string s = e["strategy"], o = e["outcome"];
    outcomes[s] += o.front();
    if (s == "auto") {
      const std::string c = e["chosen"];
      chosen[s] += c == "push" ? 'P' : c == "pass" ? 'p' : c == "none" ? '-' : '?';
    }
    // A time to goal is null without a goal (recorded as 0.0 before: the same hash).
    times[s] +=
        (e["time_to_goal_s"].is_null() ? nlohmann::json(0.0) : e["time_to_goal_s"]).dump() + ",";
  }
  for (const auto& [s, o] : outcomes)
    record[s] = {{"outcomes", o}, {"times_hash", fnv1a(times[s])}};
  record["auto"]["chosen"] = chosen["auto"];
  check_or_record("corners_seed11_24", record);
}

}  // namespace
}  // namespace mslsim
