// `mslsim tune` (matches/corners/tune.h, mslsim.tune/1): every evaluation is the very corner batch
// `corners --set` plays for its point (a second way to the same goals), the search is DIRECT's
// (its first points are the box's centre and the centres of its thirds, Jones et al. 1993), the
// best is the first highest, the validation is paired against the start, the result does not
// depend on the threads, and a stopped tune resumed from its ledger ends in the same result.
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "matches/corners/corner_benchmark.h"
#include "matches/corners/tune.h"
#include "tests/matches/corner_test_requests.h"

namespace mslsim {
namespace {

using nlohmann::json;
using testing::without_timing;

constexpr const char* kPushWeight = "agents.skill_selector.weights.push";
constexpr const char* kPassWeight = "agents.skill_selector.weights.pass";

TuneRequest small_tune(int evaluations) {
  TuneRequest t;
  t.base = testing::small_corner_request(8);
  t.base.seed = 3;
  t.base.threads = 2;
  t.base.strategies = {agents::CornerStrategy::Auto};
  t.params = {parse_tune_param(std::string(kPushWeight) + "=0.1:2", "--param"),
              parse_tune_param(std::string(kPassWeight) + "=0.2:2", "--param")};
  t.evaluations = evaluations;
  return t;
}

// Goals of auto in `corners` with the point applied by --set text (the user's route).
int corner_goals(const CornerRequest& base, const json& params, std::uint64_t seed) {
  CornerRequest r = base;
  r.seed = seed;
  for (const auto& [key, value] : params.items()) r.config.set(key + "=" + value.dump());
  return run_corners(r)["strategies"]["auto"]["goals"].get<int>();
}

TEST(Tune, EvaluationsAreTheCornerBatchesOfTheirPointsAndTheBestIsTheFirstHighest) {
  TuneRequest t = small_tune(7);
  t.validate_seed = 4;
  const json r = run_tune(t);
  EXPECT_EQ(r["schema"], "mslsim.tune/1");
  ASSERT_EQ(r["evaluations"].size(), 7u);
  // The start: the defaults' values and goals.
  EXPECT_EQ(r["start"]["params"][kPushWeight], Config::defaults().value(kPushWeight));
  EXPECT_EQ(r["start"]["train"]["goals"].get<int>(), corner_goals(t.base, json::object(), 3));
  int best_goals = -1;
  std::size_t best = 0;
  std::set<int> distinct;
  for (std::size_t i = 0; i < r["evaluations"].size(); ++i) {
    const json& e = r["evaluations"][i];
    const int goals = e["train"]["goals"];
    EXPECT_EQ(e["train"]["episodes"], 8);
    EXPECT_EQ(goals, corner_goals(t.base, e["params"], 3)) << e.dump();
    distinct.insert(goals);
    if (goals > best_goals) best_goals = goals, best = i;
  }
  EXPECT_EQ(r["best"]["evaluation"].get<std::size_t>(), best);
  EXPECT_EQ(r["best"]["params"], r["evaluations"][best]["params"]);
  EXPECT_EQ(r["best"]["train"]["goals"].get<int>(), best_goals);
  // Paired against the start: the cells count every episode; their margins are the two goals.
  const json& tp = r["best"]["train"]["against_start"];
  EXPECT_EQ(tp["both"].get<int>() + tp["a_only"].get<int>() + tp["b_only"].get<int>() +
                tp["neither"].get<int>(),
            8);
  EXPECT_EQ(tp["both"].get<int>() + tp["a_only"].get<int>(), best_goals);
  EXPECT_EQ(tp["both"].get<int>() + tp["b_only"].get<int>(),
            r["start"]["train"]["goals"].get<int>());
  // The validation: start and best on seed 4's situations, as corners plays them there.
  EXPECT_EQ(r["start"]["validation"]["goals"].get<int>(), corner_goals(t.base, json::object(), 4));
  EXPECT_EQ(r["best"]["validation"]["goals"].get<int>(),
            corner_goals(t.base, r["best"]["params"], 4));
  const json& vp = r["best"]["validation"]["against_start"];
  EXPECT_EQ(vp["both"].get<int>() + vp["a_only"].get<int>(),
            r["best"]["validation"]["goals"].get<int>());
  EXPECT_EQ(vp["both"].get<int>() + vp["b_only"].get<int>(),
            r["start"]["validation"]["goals"].get<int>());
}

// DIRECT (Jones, Perttunen and Stuckman 1993) samples the centre of the box first, then, the box
// being a cube once scaled, the points a third of each side away from it along every axis.
TEST(Tune, TheSearchIsDirects) {
  const json r = run_tune(small_tune(5));
  const auto at = [&](std::size_t i) {
    return std::make_pair(r["evaluations"][i]["params"][kPushWeight].get<double>(),
                          r["evaluations"][i]["params"][kPassWeight].get<double>());
  };
  const double cx = (0.1 + 2) / 2, cy = (0.2 + 2) / 2, dx = (2 - 0.1) / 3, dy = (2 - 0.2) / 3;
  EXPECT_NEAR(at(0).first, cx, 1e-12);
  EXPECT_NEAR(at(0).second, cy, 1e-12);
  std::vector<std::pair<double, double>> expected{
      {cx - dx, cy}, {cx + dx, cy}, {cx, cy - dy}, {cx, cy + dy}};
  for (std::size_t i = 1; i < 5; ++i) {
    bool found = false;
    for (const auto& e : expected)
      found = found || (std::abs(at(i).first - e.first) < 1e-12 &&
                        std::abs(at(i).second - e.second) < 1e-12);
    EXPECT_TRUE(found) << "evaluation " << i << ": " << at(i).first << ", " << at(i).second;
  }
  EXPECT_EQ(r["algorithm"]["stopped_by"], "budget");
}

TEST(Tune, TheResultDoesNotDependOnTheThreads) {
  TuneRequest one = small_tune(4), two = small_tune(4);
  one.base.threads = 1;
  two.base.threads = 2;
  EXPECT_EQ(without_timing(run_tune(one)).dump(), without_timing(run_tune(two)).dump());
}

// Integer keys are searched as integers: each point's value is the rounded coordinate, and a
// point that rounds onto an earlier one is that evaluation again (not played twice).
TEST(Tune, IntegerKeysAreRounded) {
  TuneRequest t = small_tune(6);
  t.params = {parse_tune_param("agents.skill_selector.goal_samples=2:4", "--param")};
  const json r = run_tune(t);
  for (const auto& e : r["evaluations"]) {
    const json& v = e["params"]["agents.skill_selector.goal_samples"];
    EXPECT_TRUE(v.is_number_integer()) << e.dump();
    EXPECT_GE(v.get<int>(), 2);
    EXPECT_LE(v.get<int>(), 4);
  }
  bool repeated = false;
  for (const auto& e : r["evaluations"])
    if (e.contains("repeat_of")) {
      repeated = true;
      EXPECT_EQ(r["evaluations"][e["repeat_of"].get<std::size_t>()]["params"], e["params"]);
      EXPECT_EQ(r["evaluations"][e["repeat_of"].get<std::size_t>()]["train"], e["train"]);
    }
  EXPECT_TRUE(repeated) << "three integers and six evaluations: some point must repeat";
}

// Stopped after k evaluations (a stop request, as SIGTERM makes it), then resumed: the result of
// the uninterrupted run, with the recorded evaluations taken from the ledger.
TEST(Tune, AStoppedTuneResumesToTheSameResult) {
  TuneRequest t = small_tune(5);
  t.validate_seed = 6;
  const json expected = without_timing(run_tune(t));
  const std::string path = std::string(MSLSIM_TEST_TMPDIR) + "/tune_resume.sqlite";
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path + suffix);
  std::atomic<int> polls{0};  // polled from the batch's threads
  LedgerOptions stop_soon{path, false, [&] { return ++polls > 40; }};  // after some episodes
  EXPECT_THROW(run_tune(t, &stop_soon), BatchStopped);
  const auto held = read_ledger(path).records.size();
  EXPECT_GE(held, 1u);
  EXPECT_LT(held, 8u) << "stopped before the end";
  LedgerOptions resume{path, true, [] { return false; }};
  const json resumed = run_tune(t, &resume);
  EXPECT_EQ(resumed["timing"]["evaluations_from_ledger"].get<std::size_t>(), held);
  EXPECT_EQ(without_timing(resumed).dump(), expected.dump());
  // A different command is refused by the ledger's identity.
  TuneRequest other = t;
  other.evaluations = 6;
  EXPECT_THROW(run_tune(other, &resume), InputError);
}

// A point the configuration refuses (the push ranking's three maxima summing past 1, thesis
// (3.3)) is recorded with the reason, plays nothing, and is never the best.
TEST(Tune, ARefusedPointIsRecordedAndNeverBest) {
  TuneRequest t = small_tune(3);
  t.params = {
      parse_tune_param("agents.push.ranking.dist.lambda_max=0.2:0.6", "--param")};  // + 0.3 + 0.3
  const json r = run_tune(t);
  ASSERT_EQ(r["evaluations"].size(), 3u);
  int refused = 0;
  for (const auto& e : r["evaluations"]) {
    const double v = e["params"]["agents.push.ranking.dist.lambda_max"];
    EXPECT_EQ(e.contains("refused"), v > 0.4 + 1e-9) << e.dump();
    if (e.contains("refused")) {
      ++refused;
      EXPECT_NE(e["refused"].get<std::string>().find("lambda_max"), std::string::npos) << e.dump();
      EXPECT_FALSE(e.contains("train"));
    }
  }
  EXPECT_EQ(refused, 1) << "the centre 0.4 and 0.2667 play, 0.5333 is refused";
  EXPECT_LE(r["best"]["params"]["agents.push.ranking.dist.lambda_max"].get<double>(), 0.4 + 1e-9);
}

TEST(Tune, BadRequestsAreInputErrors) {
  TuneRequest t = small_tune(0);
  EXPECT_THROW(run_tune(t), InputError);
  t = small_tune(3);
  t.base.strategies = {agents::CornerStrategy::Auto, agents::CornerStrategy::Push};
  EXPECT_THROW(run_tune(t), InputError);
  t = small_tune(3);
  t.params.clear();
  EXPECT_THROW(run_tune(t), InputError);
}

}  // namespace
}  // namespace mslsim
