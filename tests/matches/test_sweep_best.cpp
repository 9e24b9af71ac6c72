// A sweep's best grid point (matches/corners/sweep_best.h): the first of the highest rates, exact
// ties named, each row paired against the best on its episodes, worked by hand.
#include <gtest/gtest.h>

#include "matches/corners/sweep_best.h"

namespace mslsim {
namespace {

// Episodes 0..n-1 (draw 0), goals where `goals` has a 1.
EpisodeGoals row(const std::string& goals) {
  EpisodeGoals g;
  for (std::size_t k = 0; k < goals.size(); ++k) g[{static_cast<int>(k), 0}] = goals[k] == '1';
  return g;
}

TEST(SweepBest, TheHighestRateWinsAndEveryRowIsPairedWithIt) {
  const SweepBest b = sweep_best({row("1000000000"), row("1111100000"), row("0000011000")});
  EXPECT_EQ(b.best["row"], 1);
  EXPECT_DOUBLE_EQ(b.best["success_rate"].get<double>(), 0.5);
  EXPECT_FALSE(b.best["tie"].get<bool>());
  EXPECT_EQ(b.best["tied_rows"], nlohmann::json::array({1}));
  ASSERT_EQ(b.against_best.size(), 3u);
  // Row 0 against row 1: episode 0 both, 1-4 the best only, 5-9 neither.
  const auto& r0 = b.against_best[0];
  EXPECT_EQ(r0["both"], 1);
  EXPECT_EQ(r0["a_only"], 0);
  EXPECT_EQ(r0["b_only"], 4);
  EXPECT_EQ(r0["neither"], 5);
  EXPECT_DOUBLE_EQ(r0["mcnemar_p"].get<double>(), 0.125);  // 2 * (1/2)^4
  EXPECT_DOUBLE_EQ(r0["difference"].get<double>(), -0.4);
  EXPECT_LT(r0["difference_ci95"][0].get<double>(), -0.4);
  EXPECT_GT(r0["difference_ci95"][1].get<double>(), -0.4);
  // Row 2: 5 and 6 its own, 0-4 the best's: 2 against 5.
  const auto& r2 = b.against_best[2];
  EXPECT_EQ(r2["a_only"], 2);
  EXPECT_EQ(r2["b_only"], 5);
  EXPECT_EQ(r2["both"], 0);
  EXPECT_EQ(r2["neither"], 3);
  EXPECT_NEAR(r2["mcnemar_p"].get<double>(), 2.0 * (1.0 + 7.0 + 21.0) / 128.0,
              1e-12);  // 2 P(X <= 2), X ~ B(7, 1/2)
  // The best against itself: every episode concordant.
  EXPECT_EQ(b.against_best[1]["a_only"], 0);
  EXPECT_EQ(b.against_best[1]["b_only"], 0);
  EXPECT_DOUBLE_EQ(b.against_best[1]["mcnemar_p"].get<double>(), 1.0);
}

TEST(SweepBest, EqualRatesAreATieAndTheFirstIsNamed) {
  // 1/3 and 2/6 are the same rate (compared without rounding); the first row of them is the best.
  const SweepBest b = sweep_best({row("000"), row("100"), row("110000"), row("010")});
  EXPECT_EQ(b.best["row"], 1);
  EXPECT_TRUE(b.best["tie"].get<bool>());
  EXPECT_EQ(b.best["tied_rows"], nlohmann::json::array({1, 2, 3}));
  // Tied rows on other episodes differ nonetheless: row 3 against row 1, one each.
  EXPECT_EQ(b.against_best[3]["a_only"], 1);
  EXPECT_EQ(b.against_best[3]["b_only"], 1);
}

TEST(SweepBest, NoRowsNoBest) {
  const SweepBest b = sweep_best({});
  EXPECT_TRUE(b.best["row"].is_null());
  EXPECT_TRUE(b.against_best.empty());
}

// A push-weight sweep worked by hand: rows 0-2 score 30 of 200 for auto, row 3 scores 31;
// auto chose push 80, 120, 80 and 188 times. Rows 0 and 1 read the same and chose differently,
// row 2 reads and chose as row 0 (no mark against it, but row 1's), row 3 scores differently.
TEST(SweepBest, RowsOfTheSameGoalsButOtherChoicesAreNamed) {
  const auto strat = [](int goals, int push) {
    return nlohmann::json{{"auto",
                           {{"episodes", 200},
                            {"goals", goals},
                            {"chosen", {{"pass", 200 - push}, {"push", push}}}}}};
  };
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& [goals, push] :
       std::vector<std::pair<int, int>>{{30, 80}, {30, 120}, {30, 80}, {31, 188}})
    rows.push_back({{"strategies", strat(goals, push)}});
  const auto differ = same_rates_other_choices(rows);
  ASSERT_EQ(differ.size(), 4u);
  EXPECT_EQ(differ[0], (std::vector<std::size_t>{1}));
  EXPECT_EQ(differ[1], (std::vector<std::size_t>{0, 2}));
  EXPECT_EQ(differ[2], (std::vector<std::size_t>{1}));
  EXPECT_TRUE(differ[3].empty());
  EXPECT_EQ(choices_text(rows[3]["strategies"]["auto"]), "pass 12 / push 188");
  EXPECT_EQ(choices_text(nlohmann::json{{"goals", 1}}), "");
}

}  // namespace
}  // namespace mslsim
