// A grid parameter on the command line (tools/grid_options.h): "KEY=V1,V2,...", each value read
// and validated as --set reads it, one team's keys (home.agents.K) too; bad text named.
#include <gtest/gtest.h>

#include <string>
#include <utility>

#include "matches/config/config.h"
#include "tools/grid_options.h"

namespace mslsim::tools {
namespace {

using nlohmann::json;

constexpr const char* kPushWeight = "agents.skill_selector.weights.push";

TEST(GridOptions, ValuesAreParsedAsTheSchemaTypesThem) {
  const GridParam p = parse_grid_param(std::string(kPushWeight) + "=0.1,2,0.25", "--param");
  EXPECT_EQ(p.key, kPushWeight);
  ASSERT_EQ(p.values.size(), 3u);
  EXPECT_DOUBLE_EQ(p.values[0].get<double>(), 0.1);
  EXPECT_DOUBLE_EQ(p.values[1].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(p.values[2].get<double>(), 0.25);
  const GridParam flags = parse_grid_param("corner.fast_positioning=false,true", "--param");
  ASSERT_EQ(flags.values.size(), 2u);
  EXPECT_EQ(flags.values[0], json(false));
  EXPECT_EQ(flags.values[1], json(true));
}

TEST(GridOptions, BadTextNamesTheParamAndWhy) {
  const std::pair<std::string, std::string> cases[] = {
      {std::string(kPushWeight), "expected key=v1,v2"},
      {std::string(kPushWeight) + "=", "expected key=v1,v2"},
      {"=1,2", "expected key=v1,v2"},
      {"no.such.key=1", "unknown configuration key 'no.such.key'"},
      {std::string(kPushWeight) + "=1,x", "expected a number"},
      {std::string(kPushWeight) + "=1,nan", "NaN"},
      {std::string(kPushWeight) + "=-1", ">="},  // below the schema's minimum
      {std::string(kPushWeight) + "=1,,2", "empty, no value"},
  };
  for (const auto& [text, why] : cases) {
    try {
      parse_grid_param(text, "--param");
      ADD_FAILURE() << text << " was accepted";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("--param"), std::string::npos) << text << ": " << what;
      EXPECT_NE(what.find(why), std::string::npos) << text << ": " << what;
    }
  }
}

TEST(GridOptions, OneTeamsKeyIsKeptAsGivenAndItsBadScopeNamed) {
  const GridParam p =
      parse_grid_param("home.agents.skill_selector.weights.push=0.25,0.5,1", "--vary");
  EXPECT_EQ(p.key, "home.agents.skill_selector.weights.push");
  ASSERT_EQ(p.values.size(), 3u);
  EXPECT_EQ(p.values[2], json(1.0));
  const GridParam a = parse_grid_param("away.agents.model.impact=thesis,rigid", "--param");
  EXPECT_EQ(a.values[1], json("rigid"));
  const std::pair<const char*, const char*> cases[] = {
      {"hoem.agents.skill_selector.weights.push=1", "unknown team 'hoem'"},
      {"home.corner.duration=5", "only agents.* keys belong to one team"},
      {"away.agents.skill_selector.wieghts.push=1",
       "unknown configuration key 'away.agents.skill_selector.wieghts.push'"},
      {"home.agents.model.impact=thesis,stiff", "expected one of thesis, rigid"},
  };
  for (const auto& [text, why] : cases) {
    try {
      parse_grid_param(text, "--vary");
      ADD_FAILURE() << text << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--vary '"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << text << ": " << e.what();
    }
  }
}

}  // namespace
}  // namespace mslsim::tools
