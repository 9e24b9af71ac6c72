// `mslsim sweep` (issue 6, mslsim.sweep/1): values validated as --set validates them, every
// combination of the grid, each grid point the very corner batch `corners --set` plays, and the
// best point named by the first strategy's success rate (ties to the earlier point).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "matches/corner_benchmark.h"
#include "matches/sweep.h"

namespace mslsim {
namespace {

using nlohmann::json;

constexpr const char* kPushWeight = "agents.skill_selector.weights.push";
constexpr const char* kSearch = "agents.set_play.corner_spot_search";

json without_timing(json j) {
  j.erase("timing");
  return j;
}

TEST(SweepParam, ValuesAreParsedAsTheSchemaTypesThem) {
  const Config c = Config::defaults();
  const SweepParam p = parse_sweep_param(std::string(kPushWeight) + "=0.1,2,0.25", c);
  EXPECT_EQ(p.key, kPushWeight);
  ASSERT_EQ(p.values.size(), 3u);
  EXPECT_DOUBLE_EQ(p.values[0].get<double>(), 0.1);
  EXPECT_DOUBLE_EQ(p.values[1].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(p.values[2].get<double>(), 0.25);
  const SweepParam flags = parse_sweep_param("corner.fast_positioning=false,true", c);
  ASSERT_EQ(flags.values.size(), 2u);
  EXPECT_EQ(flags.values[0], json(false));
  EXPECT_EQ(flags.values[1], json(true));
}

TEST(SweepParam, BadTextNamesTheParamAndWhy) {
  const Config c = Config::defaults();
  const std::pair<std::string, std::string> cases[] = {
      {std::string(kPushWeight), "expected key=v1,v2"},
      {std::string(kPushWeight) + "=", "expected key=v1,v2"},
      {"=1,2", "expected key=v1,v2"},
      {"no.such.key=1", "unknown configuration key 'no.such.key'"},
      {std::string(kPushWeight) + "=1,x", "expected a number"},
      {std::string(kPushWeight) + "=1,nan", "NaN"},
      {std::string(kPushWeight) + "=-1", ">="},  // below the schema's minimum
      {std::string(kPushWeight) + "=1,,2", "expected a number"},
  };
  for (const auto& [text, why] : cases) {
    try {
      parse_sweep_param(text, c);
      ADD_FAILURE() << text << " was accepted";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("--param"), std::string::npos) << text << ": " << what;
      EXPECT_NE(what.find(why), std::string::npos) << text << ": " << what;
    }
  }
}

TEST(SweepGrid, IsEveryCombinationTheFirstParameterSlowest) {
  const SweepParam a{"a", {json(1), json(2)}};
  const SweepParam b{"b", {json("x"), json("y"), json("z")}};
  const auto grid = sweep_grid({a, b});
  ASSERT_EQ(grid.size(), 6u);
  int k = 0;
  for (int i : {1, 2})
    for (const char* s : {"x", "y", "z"}) {
      ASSERT_EQ(grid[static_cast<std::size_t>(k)].size(), 2u);
      EXPECT_EQ(grid[static_cast<std::size_t>(k)][0], std::make_pair(std::string("a"), json(i))) << k;
      EXPECT_EQ(grid[static_cast<std::size_t>(k)][1], std::make_pair(std::string("b"), json(s))) << k;
      ++k;
    }
  EXPECT_EQ(sweep_grid({a}).size(), 2u);
}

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
  const Config& c = base.config;
  const std::vector<SweepParam> grid = {parse_sweep_param(std::string(kSearch) + "=2.5,0", c),
                                        parse_sweep_param(std::string(kPushWeight) + "=0.1,2", c)};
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
  // The table marks that row and names it.
  const std::string table = sweep_table(result);
  EXPECT_NE(table.find("best (by auto success rate): " + result["best"]["params"].dump()), std::string::npos) << table;
  // The same again with one thread: the grid's results do not depend on it.
  CornerRequest serial = base;
  serial.threads = 1;
  EXPECT_EQ(without_timing(run_sweep(serial, grid)), without_timing(result));
}

TEST(Sweep, NoParameterOrOneKeyTwiceIsAnError) {
  const CornerRequest base = small_request();
  EXPECT_THROW(run_sweep(base, {}), InputError);
  const SweepParam p = parse_sweep_param(std::string(kPushWeight) + "=0.5,1", base.config);
  try {
    run_sweep(base, {p, p});
    ADD_FAILURE() << "a key given twice was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("given twice"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mslsim
