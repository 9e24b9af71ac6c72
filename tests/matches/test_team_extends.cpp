// Team files that extend others (docs/design.md §5b): a preset or a file as the parent,
// chains of both, relative paths relative to the extending file, each team overriding only what
// it names; a cycle names its files, a missing parent is named.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "matches/config/agent_params.h"
#include "matches/config/team_file.h"

namespace mslsim {
namespace {

namespace fs = std::filesystem;

constexpr const char* kPush = "agents.skill_selector.weights.push";
constexpr const char* kPass = "agents.skill_selector.weights.pass";
constexpr const char* kImpact = "agents.model.impact";

// A fresh folder per test: tests run in parallel.
fs::path folder() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::path(MSLSIM_TEST_TMPDIR) / "team_extends" / info->name();
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
  return path.string();
}

std::string error_of(const std::string& team) {
  try {
    load_team(team, Config::defaults());
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << team << " loaded";
  return "";
}

TEST(TeamExtends, APresetParentThenTheFilesOwnParameters) {
  const fs::path dir = folder();
  const std::string a = write(dir / "a.json", R"({"name": "a", "extends": "thesis2013",
      "parameters": {"skill_selector": {"weights": {"pass": 1.4}}, "model": {"impact": "rigid"}}})");
  const Config base = Config::defaults();
  const TeamSpec t = load_team(a, base), parent = load_team("thesis2013", base);
  EXPECT_EQ(t.name, "a");
  EXPECT_EQ(t.origin, a);
  EXPECT_EQ(t.extends, std::vector<std::string>{"thesis2013"});
  EXPECT_DOUBLE_EQ(t.config.number(kPass), 1.4);
  EXPECT_EQ(t.config.text(kImpact), "rigid");
  // Everything else is the parent's.
  Config expected = parent.config;
  expected.set_value(kPass, 1.4, "test");
  expected.set_value(kImpact, "rigid", "test");
  EXPECT_EQ(t.config, expected);
  EXPECT_DOUBLE_EQ(t.config.number(kPush), parent.config.number(kPush));
}

TEST(TeamExtends, AChainOfFilesWithRelativePathsFromEachFile) {
  const fs::path dir = folder();
  // leaf.json in dir/teams extends ../base/mid.json, which extends root.json beside itself.
  write(
      dir / "base" / "root.json",
      R"({"name": "root", "parameters": {"skill_selector": {"weights": {"push": 0.2, "pass": 0.7}}}})");
  write(dir / "base" / "mid.json", R"({"name": "mid", "extends": "root.json",
      "parameters": {"skill_selector": {"weights": {"push": 0.3}}}})");
  const std::string leaf =
      write(dir / "teams" / "leaf.json", R"({"name": "leaf", "extends": "../base/mid.json",
      "parameters": {"model": {"impact": "rigid"}}})");
  const TeamSpec t = load_team(leaf, Config::defaults());
  EXPECT_EQ(t.name, "leaf");
  EXPECT_DOUBLE_EQ(t.config.number(kPush), 0.3);  // mid over root
  EXPECT_DOUBLE_EQ(t.config.number(kPass), 0.7);  // root's, untouched by mid and leaf
  EXPECT_EQ(t.config.text(kImpact), "rigid");
  ASSERT_EQ(t.extends.size(), 2u);
  EXPECT_EQ(fs::path(t.extends[0]), (dir / "base" / "mid.json").lexically_normal());
  EXPECT_EQ(fs::path(t.extends[1]), (dir / "base" / "root.json").lexically_normal());
  // A file without extends is laid over the embedded defaults.
  const TeamSpec root = load_team((dir / "base" / "root.json").string(), Config::defaults());
  Config expected = Config::defaults();
  expected.set_value(kPush, 0.2, "test");
  expected.set_value(kPass, 0.7, "test");
  EXPECT_EQ(root.config, expected);
}

TEST(TeamExtends, ACycleNamesItsFiles) {
  const fs::path dir = folder();
  const std::string a = write(dir / "a.json", R"({"name": "a", "extends": "b.json"})");
  write(dir / "b.json", R"({"name": "b", "extends": "c.json"})");
  write(dir / "c.json", R"({"name": "c", "extends": "./b.json"})");
  const std::string e = error_of(a);
  EXPECT_NE(e.find("cycle"), std::string::npos) << e;
  EXPECT_NE(e.find((dir / "b.json").string() + " -> " + (dir / "c.json").string() + " -> " +
                   (dir / "b.json").string()),
            std::string::npos)
      << e;
  const std::string self = write(dir / "self.json", R"({"name": "self", "extends": "self.json"})");
  EXPECT_NE(error_of(self).find("cycle"), std::string::npos) << error_of(self);
}

TEST(TeamExtends, AMissingParentIsNamed) {
  const fs::path dir = folder();
  const std::string a = write(dir / "a.json", R"({"name": "a", "extends": "nowhere.json"})");
  const std::string e = error_of(a);
  EXPECT_NE(e.find("a.json"), std::string::npos) << e;
  EXPECT_NE(e.find("extends 'nowhere.json'"), std::string::npos) << e;
  EXPECT_NE(e.find("thesis2013"), std::string::npos) << "the presets are listed: " << e;
  // A parent's own bad key names the parent.
  write(dir / "bad.json", R"({"name": "bad", "parameters": {"push": {"poi_min_dits": 1}}})");
  const std::string child =
      write(dir / "child.json", R"({"name": "child", "extends": "bad.json"})");
  const std::string e2 = error_of(child);
  EXPECT_NE(e2.find("bad.json"), std::string::npos) << e2;
  EXPECT_NE(e2.find("agents.push.poi_min_dits"), std::string::npos) << e2;
  // extends must be a name.
  const std::string empty = write(dir / "empty.json", R"({"name": "e", "extends": ""})");
  EXPECT_NE(error_of(empty).find("\"extends\""), std::string::npos) << error_of(empty);
  const std::string number = write(dir / "number.json", R"({"name": "n", "extends": 3})");
  EXPECT_NE(error_of(number).find("\"extends\""), std::string::npos) << error_of(number);
}

// Every preset loads, and one that extends names its chain.
TEST(TeamExtends, EveryPresetResolves) {
  for (const auto& name : team_preset_names()) {
    const TeamSpec t = load_team(name, Config::defaults());
    EXPECT_EQ(t.origin, name);
    for (const auto& parent : t.extends) {
      const auto names = team_preset_names();
      EXPECT_NE(std::find(names.begin(), names.end(), parent), names.end())
          << name << " extends " << parent;
    }
    EXPECT_NO_THROW(agent_params(t.config)) << name;
  }
}

}  // namespace
}  // namespace mslsim
