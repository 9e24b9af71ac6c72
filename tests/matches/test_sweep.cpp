// `mslsim sweep` (mslsim.sweep/1): each grid point the very corner batch `corners --set`
// plays, the best point named by the first strategy's success rate (ties to the earlier point),
// a one-team key reaching that team only.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "matches/corners/corner_benchmark.h"
#include "matches/corners/sweep.h"
#include "tests/matches/corner_test_requests.h"

namespace mslsim {
namespace {

using nlohmann::json;

constexpr const char* kPushWeight = "agents.skill_selector.weights.push";
constexpr const char* kSearch = "agents.set_play.corner_spot_search";

using testing::without_timing;

CornerRequest small_request() {
  CornerRequest r;
  r.config = Config::defaults();
  r.seed = 5;
  r.episodes = 6;
  r.threads = 2;
  r.strategies = {agents::CornerStrategy::Auto, agents::CornerStrategy::Push};
  return r;
}

// Each row is what `mslsim corners --set key=value` gives on the same episodes (a second way to
// the same batch), and the best row is the first with the highest auto success rate (auto is
// listed first: it judges).
TEST(Sweep, EachRowIsTheCornerBatchOfItsSettingAndTheBestIsNamed) {
  const CornerRequest base = small_request();
  const std::vector<GridParam> grid = {{kSearch, {2.5, 0.0}}, {kPushWeight, {0.1, 2.0}}};
  const json result = run_sweep(base, grid);
  EXPECT_EQ(result["schema"], "mslsim.sweep/1");
  EXPECT_EQ(result["judged_by"], "auto");
  ASSERT_EQ(result["rows"].size(), 4u);
  double best_rate = -1.0, worst_rate = 2.0;
  std::size_t best_row = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    const json& row = result["rows"][i];
    CornerRequest one = base;
    const double search = i < 2 ? 2.5 : 0.0, weight = i % 2 ? 2.0 : 0.1;
    EXPECT_DOUBLE_EQ(row["params"][kSearch].get<double>(), search) << i;
    EXPECT_DOUBLE_EQ(row["params"][kPushWeight].get<double>(), weight) << i;
    one.config.set(std::string(kSearch) + "=" + std::to_string(search));
    one.config.set(std::string(kPushWeight) + "=" + std::to_string(weight));
    const json direct = without_timing(run_corners(one));
    EXPECT_EQ(row["strategies"], direct["strategies"]) << i;
    EXPECT_EQ(row["paired"], direct["paired"]) << i;
    EXPECT_EQ(row["config_hash"], direct["config_hash"]) << i;
    const double rate = row["strategies"]["auto"]["success_rate"].get<double>();
    worst_rate = std::min(worst_rate, rate);
    if (rate > best_rate) {
      best_rate = rate;
      best_row = i;
    }
  }
  ASSERT_LT(worst_rate, best_rate) << "every grid point alike: the case would not test the choice";
  EXPECT_EQ(result["best"]["row"].get<std::size_t>(), best_row);
  EXPECT_EQ(result["best"]["params"], result["rows"][best_row]["params"]);
  EXPECT_DOUBLE_EQ(result["best"]["success_rate"].get<double>(), best_rate);
  // Rows of the best rate are named as ties; each row's pairing with the best counts every episode,
  // and its discordant cells differ by the two rows' goals.
  const int episodes = base.episodes;
  const int best_goals = result["rows"][best_row]["strategies"]["auto"]["goals"];
  json tied = json::array();
  for (std::size_t i = 0; i < 4; ++i) {
    const json& row = result["rows"][i];
    if (row["strategies"]["auto"]["success_rate"].get<double>() == best_rate) tied.push_back(i);
    const json& vs = row["against_best"];
    EXPECT_EQ(vs["row"].get<std::size_t>(), best_row);
    EXPECT_EQ(vs["both"].get<int>() + vs["a_only"].get<int>() + vs["b_only"].get<int>() +
                  vs["neither"].get<int>(),
              episodes);
    EXPECT_EQ(vs["a_only"].get<int>() - vs["b_only"].get<int>(),
              row["strategies"]["auto"]["goals"].get<int>() - best_goals);
  }
  EXPECT_EQ(result["best"]["tied_rows"], tied);
  EXPECT_EQ(result["best"]["tie"].get<bool>(), tied.size() > 1);
  EXPECT_EQ(result["rows"][best_row]["against_best"]["mcnemar_p"].get<double>(), 1.0);
  // The table marks that row and names it.
  const std::string table = sweep_table(result);
  EXPECT_NE(table.find("best (by auto success rate): "), std::string::npos) << table;
  EXPECT_NE(table.find(result["best"]["params"].dump()), std::string::npos) << table;
  EXPECT_EQ(table.find(" \n"), std::string::npos) << "no line ends in a space: " << table;
  // The same again with one thread: the grid's results do not depend on it.
  CornerRequest serial = base;
  serial.threads = 1;
  EXPECT_EQ(without_timing(run_sweep(serial, grid)), without_timing(result));
}

// A one-team key (--param home.agents.K=..) moves the home team only: each row's home team has
// its own hash, the away team one for all rows, and a row is `corners --set home.agents.K=V`.
TEST(Sweep, AOneTeamKeyReachesThatTeamOnly) {
  CornerRequest base = small_request();
  base.episodes = 2;
  const std::string key = std::string("home.") + kPushWeight;
  const json result = run_sweep(base, {{key, {0.1, 2.0}}});
  ASSERT_EQ(result["rows"].size(), 2u);
  const json& a = result["rows"][0];
  const json& b = result["rows"][1];
  EXPECT_DOUBLE_EQ(a["params"][key].get<double>(), 0.1);
  EXPECT_NE(a["teams"]["home"]["config_hash"], b["teams"]["home"]["config_hash"]);
  EXPECT_EQ(a["teams"]["away"]["config_hash"], b["teams"]["away"]["config_hash"]);
  EXPECT_NE(a["config_hash"], b["config_hash"]);
  CornerRequest one = base;
  one.config.set(key + "=2");
  const json direct = without_timing(run_corners(one));
  EXPECT_EQ(b["strategies"], direct["strategies"]);
  EXPECT_EQ(b["config_hash"], direct["config_hash"]);
  EXPECT_EQ(b["teams"], direct["teams"]);
  // The away team is the one an unswept run plays.
  const json unswept = without_timing(run_corners(base));
  EXPECT_EQ(a["teams"]["away"], unswept["teams"]["away"]);
  // The sweep itself names the teams it was laid over: the unswept run's.
  EXPECT_EQ(result["teams"], unswept["teams"]);
}

TEST(Sweep, NoParameterOrOneKeyTwiceIsAnError) {
  const CornerRequest base = small_request();
  EXPECT_THROW(run_sweep(base, {}), InputError);
  const GridParam p{kPushWeight, {0.5, 1.0}};
  try {
    run_sweep(base, {p, p});
    ADD_FAILURE() << "a key given twice was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("given twice"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mslsim
