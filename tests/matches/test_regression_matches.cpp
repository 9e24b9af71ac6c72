// Regression matches (issue 6): fixed-seed matches and corner episodes whose log hashes are kept
// in tests/matches/golden/regression_hashes.json. Any change of behaviour changes a hash.
// After an intended change, re-record them with:
//   MSLSIM_RERECORD_GOLDEN=1 tools/run test -L regression_tests
// and commit the new file together with the change that explains it.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "matches/corner_benchmark.h"
#include "matches/match_runner.h"

namespace mslsim {
namespace {

const std::string kGoldenPath = std::string(MSLSIM_SOURCE_DIR) + "/tests/matches/golden/regression_hashes.json";

std::string tmp(const std::string& name) { return std::string(MSLSIM_TEST_TMPDIR) + "/" + name; }

std::string file_hash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a 64
  char c;
  while (in.get(c)) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  std::ostringstream o;
  o << std::hex << h;
  return o.str();
}

nlohmann::json golden() {
  std::ifstream in(kGoldenPath);
  if (!in) return nlohmann::json::object();
  return nlohmann::json::parse(in);
}

void check_or_record(const std::string& name, const std::string& hash) {
  if (std::getenv("MSLSIM_RERECORD_GOLDEN")) {
    nlohmann::json g = golden();
    g[name] = hash;
    std::ofstream(kGoldenPath) << g.dump(2) << "\n";
    GTEST_SKIP() << "re-recorded " << name << " = " << hash;
  }
  const nlohmann::json g = golden();
  ASSERT_TRUE(g.contains(name)) << name << " has no golden hash: re-record with MSLSIM_RERECORD_GOLDEN=1";
  EXPECT_EQ(hash, g[name].get<std::string>()) << name << ": the log changed (if intended, re-record)";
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
  std::string hashes[2];
  for (int run = 0; run < 2; ++run) {
    const std::string log = tmp(std::string(c.name) + "_" + std::to_string(run) + ".log");
    play_match({config, c.seed, c.home, c.away, log});
    hashes[run] = file_hash(log);
  }
  EXPECT_EQ(hashes[0], hashes[1]) << "the same seed and config must give a byte-identical log";
  check_or_record(c.name, hashes[0]);
}

INSTANTIATE_TEST_SUITE_P(Matches, RegressionMatch,
                         ::testing::Values(MatchCase{"match_thesis_vs_thesis_2024", "thesis2013", "thesis2013", "msl2024", 1},
                                           MatchCase{"match_thesis_vs_averse_2016", "thesis2013", "push_averse", "msl2016", 2}),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

TEST(RegressionCorners, EpisodeLogsAreGolden) {
  for (auto strategy : {agents::CornerStrategy::Push, agents::CornerStrategy::Handle, agents::CornerStrategy::Auto}) {
    CornerRequest req;
    req.config = Config::defaults();
    req.seed = 7;
    req.log_dir = tmp("regression_corners");
    std::filesystem::create_directories(*req.log_dir);
    play_corner_episode(req, 3, strategy);
    const std::string name = "corner_3_" + std::string(agents::to_string(strategy));
    check_or_record(name, file_hash(*req.log_dir + "/" + name + ".log"));
  }
}

}  // namespace
}  // namespace mslsim
