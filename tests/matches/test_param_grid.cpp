// A grid over configuration keys (matches/config/param_grid.h): every combination, the first
// parameter varying slowest, and its points' labels.
#include <gtest/gtest.h>

#include "matches/config/param_grid.h"

namespace mslsim {
namespace {

using nlohmann::json;

TEST(ParamGrid, IsEveryCombinationTheFirstParameterSlowest) {
  const GridParam a{"a", {json(1), json(2)}};
  const GridParam b{"b", {json("x"), json("y"), json("z")}};
  const auto grid = grid_points({a, b});
  ASSERT_EQ(grid.size(), 6u);
  int k = 0;
  for (int i : {1, 2})
    for (const char* s : {"x", "y", "z"}) {
      ASSERT_EQ(grid[static_cast<std::size_t>(k)].size(), 2u);
      EXPECT_EQ(grid[static_cast<std::size_t>(k)][0], std::make_pair(std::string("a"), json(i)))
          << k;
      EXPECT_EQ(grid[static_cast<std::size_t>(k)][1], std::make_pair(std::string("b"), json(s)))
          << k;
      ++k;
    }
  EXPECT_EQ(grid_points({a}).size(), 2u);
}

TEST(ParamGrid, APointsLabelIsItsKeysAndValuesInOrder) {
  const GridPoint p{{"home.agents.skill_selector.weights.push", json(0.25)},
                    {"corner.fast_positioning", json(false)}};
  EXPECT_EQ(grid_point_label(p),
            "home.agents.skill_selector.weights.push=0.25,corner.fast_positioning=false");
  EXPECT_EQ(grid_point_label({}), "");
  // As typed on the command line: a number stored as a double in its shortest exact text, a
  // string without quotes.
  EXPECT_EQ(
      grid_point_label({{"k", json(2.0)}, {"m", json("rigid")}, {"n", json(0.1)}, {"i", json(3)}}),
      "k=2,m=rigid,n=0.1,i=3");
}

}  // namespace
}  // namespace mslsim
