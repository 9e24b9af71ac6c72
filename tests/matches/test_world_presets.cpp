// The world preset robocup2016 (matches/config/worlds/robocup2016.json, docs/refbox.md "Fitting a
// world to a real log"): a configuration file that reads, sets the robots' speed limit of the
// truth and of both teams' planning to Tech United's quoted p99 (2.84 m/s), and nothing else; the
// embedded defaults (thesis2013) are not changed by it.
#include <gtest/gtest.h>

#include "matches/config/config.h"

namespace mslsim {
namespace {

const std::string kPreset =
    std::string(MSLSIM_SOURCE_DIR) + "/matches/config/worlds/robocup2016.json";

TEST(WorldPresets, Robocup2016SetsTheSpeedLimitAndNothingElse) {
  Config c = Config::defaults();
  c.merge_file(kPreset);
  EXPECT_DOUBLE_EQ(c.number("robot.max_speed"), 2.84);
  EXPECT_DOUBLE_EQ(c.number("agents.robot.max_speed"), 2.84);
  nlohmann::json preset = c.to_json(), defaults = Config::defaults().to_json();
  preset["robot"].erase("max_speed");
  preset["agents"]["robot"].erase("max_speed");
  defaults["robot"].erase("max_speed");
  defaults["agents"]["robot"].erase("max_speed");
  EXPECT_EQ(preset, defaults) << "every other key keeps its default";
  EXPECT_DOUBLE_EQ(Config::defaults().number("robot.max_speed"), 5.0) << "thesis2013 unchanged";
}

}  // namespace
}  // namespace mslsim
