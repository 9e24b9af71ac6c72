// The cross-fitted oracle (matches/corners/ev_oracle.h): a hand-worked batch with both tie
// rules, and many seeded random batches against a second, straightforward implementation
// written from the definition (per situation and half: count, choose, score the other half).
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <set>

#include "matches/corners/corner_batch.h"
#include "matches/corners/ev_oracle.h"
#include "matches/statistics.h"
#include "tests/matches/corner_test_requests.h"

namespace mslsim {
namespace {

DrawOutcome unit(int k, int d, bool p, bool h, bool a, const char* chosen) {
  return {k, d, p, h, a, chosen};
}

// Situation 0: push scores in draws 0, 2, 3, handle in 1; situation 1: handle in 1 and 3.
// Even half of 0: push 2 - 0: push, scored on draws 1, 3: 1 goal. Odd half of 0: 1 - 1, a
// tie: the odd half over the batch has push 1, handle 3: handle, scored on draws 0, 2: none.
// Even half of 1: 0 - 0, a tie: the even half over the batch has push 2, handle 0: push,
// scored on draws 1, 3: none. Odd half of 1: handle 2 - 0, scored on 0, 2: none. 1 goal of 8.
std::vector<DrawOutcome> worked() {
  return {unit(0, 0, true, false, true, "push"),   unit(0, 1, false, true, false, "push"),
          unit(0, 2, true, false, false, "push"),  unit(0, 3, true, false, true, "push"),
          unit(1, 0, false, false, false, "pass"), unit(1, 1, false, true, false, "pass"),
          unit(1, 2, false, false, false, "pass"), unit(1, 3, false, true, false, "pass")};
}

TEST(EvOracle, AWorkedBatch) {
  const CrossFitOracle o = cross_fitted_oracle(worked());
  EXPECT_EQ(o.episodes, 8);
  EXPECT_EQ(o.goals, 1);
  EXPECT_EQ(o.auto_goals, 2);
  // Agrees: situation 0's odd draws (push favoured, auto pushed), situation 1's even draws
  // (handle favoured, auto passed): 4 of 8.
  EXPECT_EQ(o.auto_agrees, 4);
  // Paired with auto: the oracle's one goal (0, 3) is auto's too; auto alone scored (0, 0).
  EXPECT_EQ(o.against_auto.both, 1);
  EXPECT_EQ(o.against_auto.a_only, 0);
  EXPECT_EQ(o.against_auto.b_only, 1);
  EXPECT_EQ(o.against_auto.neither, 6);
}

TEST(EvOracle, AFullTieGoesToThePush) {
  // Even half: no goal at all, over the batch neither: push, which misses draw 1; the odd
  // half's handle misses draw 0.
  const CrossFitOracle o = cross_fitted_oracle(
      {unit(0, 0, false, false, false, "push"), unit(0, 1, false, true, true, "pass")});
  EXPECT_EQ(o.episodes, 2);
  EXPECT_EQ(o.goals, 0);
}

TEST(EvOracle, OneDrawScoresNothing) {
  EXPECT_EQ(cross_fitted_oracle({unit(0, 0, true, false, false, "push")}).episodes, 0);
}

// The definition, step by step, with nothing shared with the code under test.
struct Expected {
  long episodes = 0, goals = 0, agrees = 0;
};
Expected straightforward(const std::vector<DrawOutcome>& units) {
  std::set<int> situations;
  for (const auto& u : units) situations.insert(u.episode);
  long batch_push[2] = {0, 0}, batch_handle[2] = {0, 0};
  for (const auto& u : units) {
    batch_push[u.draw % 2] += u.push ? 1 : 0;
    batch_handle[u.draw % 2] += u.handle ? 1 : 0;
  }
  Expected e;
  for (int k : situations) {
    bool has[2] = {false, false};
    for (const auto& u : units)
      if (u.episode == k) has[u.draw % 2] = true;
    if (!has[0] || !has[1]) continue;
    for (int half = 0; half < 2; ++half) {
      long p = 0, h = 0;
      for (const auto& u : units)
        if (u.episode == k && u.draw % 2 == half) {
          p += u.push;
          h += u.handle;
        }
      std::string play;
      if (p > h)
        play = "push";
      else if (h > p)
        play = "handle";
      else if (batch_push[half] > batch_handle[half])
        play = "push";
      else if (batch_handle[half] > batch_push[half])
        play = "handle";
      else
        play = "push";
      for (const auto& u : units) {
        if (u.episode != k || u.draw % 2 == half) continue;
        e.episodes += 1;
        e.goals += play == "push" ? u.push : u.handle;
        e.agrees += (play == "push") == (u.auto_chosen == "push");
      }
    }
  }
  return e;
}

TEST(EvOracle, RandomBatchesMatchTheDefinition) {
  std::mt19937_64 rng(2026);
  for (int c = 0; c < 300; ++c) {
    std::vector<DrawOutcome> units;
    const int situations = 1 + static_cast<int>(rng() % 12),
              draws = 1 + static_cast<int>(rng() % 7);
    const double p_push = static_cast<double>(rng() % 100) / 100.0,
                 p_handle = static_cast<double>(rng() % 100) / 100.0;
    std::bernoulli_distribution push(p_push), handle(p_handle), coin(0.5);
    for (int k = 0; k < situations; ++k)
      for (int d = 0; d < draws; ++d) {
        if (coin(rng) && coin(rng) && coin(rng)) continue;  // now and then a unit missing
        const bool p = push(rng), h = handle(rng);
        const bool pushes = coin(rng);
        units.push_back({k, d, p, h, pushes ? p : h, pushes ? "push" : "pass"});
      }
    const Expected e = straightforward(units);
    const CrossFitOracle o = cross_fitted_oracle(units);
    ASSERT_EQ(o.episodes, e.episodes) << "case " << c;
    ASSERT_EQ(o.goals, e.goals) << "case " << c;
    ASSERT_EQ(o.auto_agrees, e.agrees) << "case " << c;
  }
}

// A real batch: the result's selection.ev_oracle and ev_regret recomputed from its
// episode_results by the definition.
TEST(EvOracle, ARealResultMatchesTheDefinitionOfItsEpisodes) {
  CornerRequest req = testing::small_corner_request(4);
  req.draws = 4;
  req.threads = 2;
  const nlohmann::json r = run_corners(req);
  std::map<std::pair<int, int>, DrawOutcome> by_unit;
  for (const auto& e : r["episode_results"]) {
    DrawOutcome& u = by_unit[{e["episode"].get<int>(), e["draw"].get<int>()}];
    u.episode = e["episode"];
    u.draw = e["draw"];
    const bool goal = e["outcome"] == "goal";
    if (e["strategy"] == "push") u.push = goal;
    if (e["strategy"] == "handle") u.handle = goal;
    if (e["strategy"] == "auto") {
      u.automatic = goal;
      u.auto_chosen = e["decision"]["chosen"];
    }
  }
  std::vector<DrawOutcome> units;
  long auto_goals = 0;
  for (const auto& [key, u] : by_unit) {
    units.push_back(u);
    auto_goals += u.automatic;
  }
  const Expected e = straightforward(units);
  const nlohmann::json& sel = r["selection"];
  ASSERT_TRUE(sel.contains("ev_oracle")) << sel.dump();
  EXPECT_EQ(sel["ev_oracle"]["episodes"], e.episodes);
  EXPECT_EQ(e.episodes, 16);
  EXPECT_EQ(sel["ev_oracle"]["goals"], e.goals);
  const Interval w = wilson_interval(e.goals, e.episodes);
  EXPECT_DOUBLE_EQ(sel["ev_oracle"]["ci95"][0].get<double>(), w.lo);
  EXPECT_DOUBLE_EQ(sel["ev_oracle"]["ci95"][1].get<double>(), w.hi);
  EXPECT_EQ(sel["ev_regret"]["goals"], e.goals - auto_goals);
  EXPECT_EQ(sel["ev_auto_agrees"]["agrees"], e.agrees);
}

}  // namespace
}  // namespace mslsim
