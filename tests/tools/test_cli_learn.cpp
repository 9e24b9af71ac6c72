// `mslsim learn corner-selector` as a user meets it (docs/corners.md "A selector that learns"): a
// small real version, learned on two seeded results and played on a third through a team file
// that names the model relative to itself; auto plays exactly the forced play it chose, and that
// choice is the play with the higher predicted success on the decision's own features (worked
// here from the model's numbers); the model is in the configuration hash; bad models and bad
// learning inputs are exit 2 naming them.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/tools/cli_runner.h"

namespace mslsim::testing {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

// The model's predicted success of one play for a decision's features, from the file's numbers.
double predicted(const json& model, const char* play, const json& features) {
  const json& p = model["plays"][play];
  double z = p["intercept"].get<double>();
  for (std::size_t j = 0; j < model["features"].size(); ++j) {
    const json& v = features[model["features"][j].get<std::string>()];
    if (v.is_null()) continue;
    z += p["coef"][j].get<double>() * (v.get<double>() - p["mean"][j].get<double>()) /
         p["sd"][j].get<double>();
  }
  return 1.0 / (1.0 + std::exp(-z));
}

// Two training results (seeds 31 and 32), learned from once for every test of this file.
struct Learned {
  std::string dir, model;
  json doc;
};
const Learned& learned() {
  static const Learned l = [] {
    Learned out;
    out.dir = tmp_path("learn");
    fs::create_directories(out.dir + "/teams");
    for (const char* seed : {"31", "32"}) {
      const CliResult r = run_mslsim(
          std::string("corners --episodes 16 --draws 2 --strategy push,handle --quiet ") +
          "--threads 2 --seed " + seed + " --json " + out.dir + "/train" + seed + ".json");
      EXPECT_EQ(r.exit_code, 0) << r.err;
    }
    out.model = out.dir + "/teams/model.json";
    const CliResult r = run_mslsim("learn corner-selector " + out.dir + "/train31.json " + out.dir +
                                   "/train32.json --folds 3 -o " + out.model);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "cv policy")) << r.out;
    out.doc = json::parse(slurp(out.model));
    // A team that names the model relative to its own file.
    write(
        out.dir + "/teams/learned.json",
        R"({"name": "learned", "parameters": {"skill_selector": {"corner_model": "model.json"}}})");
    return out;
  }();
  return l;
}

TEST(CliLearn, TheModelNamesItsInputsAndFigures) {
  const json& m = learned().doc;
  EXPECT_EQ(m["schema"], "mslsim.corner_model/1");
  EXPECT_EQ(m["training"]["results"].size(), 2u);
  EXPECT_EQ(m["training"]["results"][0]["seed"], 31);
  EXPECT_EQ(m["training"]["units"], 64);  // 2 results x 16 situations x 2 draws
  EXPECT_EQ(m["training"]["situations"], 32);
  EXPECT_EQ(m["cv"]["folds"], 3);
  EXPECT_EQ(m["features"].size(), m["plays"]["push"]["coef"].size());
  // Learning is deterministic: the same inputs give the same model, byte for byte.
  const std::string again = tmp_path("learn/again.json");
  const CliResult r = run_mslsim("learn corner-selector " + learned().dir + "/train31.json " +
                                 learned().dir + "/train32.json --folds 3 --quiet -o " + again);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(again), slurp(learned().model));
}

// Both decision points (a parameterised test's name would hold a '/', which cli_runner.h puts in
// its output files' names).
TEST(CliLearn, LearnedAutoPlaysTheForcedPlayItChoseOnUnseenSituations) {
  const json& model = learned().doc;
  for (const std::string decide : {"taker", "setup"}) {
    SCOPED_TRACE(decide);
    const std::string out = tmp_path("learn/play_" + decide + ".json");
    const CliResult r =
        run_mslsim("corners --episodes 10 --seed 33 --threads 2 --quiet --home " + learned().dir +
                   "/teams/learned.json --decide " + decide + " --json " + out);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json result = json::parse(slurp(out));
    std::map<std::pair<int, std::string>, json> by;
    for (const auto& e : result["episode_results"])
      by[{e["episode"].get<int>(), e["strategy"].get<std::string>()}] = e;
    int decided = 0;
    for (int k = 0; k < 10; ++k) {
      const json& a = by.at({k, "auto"});
      if (!a.contains("decision")) continue;
      ++decided;
      EXPECT_EQ(a["decision"]["at"], decide);
      const std::string chosen = a["decision"]["chosen"];
      const json& f = a["decision"]["features"];
      const bool push = predicted(model, "push", f) > predicted(model, "handle", f);
      EXPECT_EQ(chosen, push ? "push" : "pass") << "episode " << k;
      const json& forced = by.at({k, chosen == "push" ? "push" : "handle"});
      EXPECT_EQ(forced["outcome"], a["outcome"]) << "episode " << k << ", auto chose " << chosen;
      EXPECT_EQ(forced["time_to_goal_s"], a["time_to_goal_s"]) << "episode " << k;
      for (const char* s : {"push", "handle"})
        EXPECT_EQ(by.at({k, s})["decision"]["free_choice"], chosen) << "episode " << k << " " << s;
    }
    EXPECT_GE(decided, 8);
    EXPECT_TRUE(result["selection"]["consistency"]["mismatches"].empty());
  }
}

TEST(CliLearn, TheConfigurationHashCoversTheModelsContent) {
  const Learned& l = learned();
  auto hash = [](const std::string& args) {
    const CliResult r = run_mslsim("corners --episodes 1 --strategy push --quiet --json - " + args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return json::parse(r.out)["config_hash"].get<std::string>();
  };
  const std::string none = hash(""), with = hash("--home " + l.dir + "/teams/learned.json");
  EXPECT_NE(none, with);
  // Another model under the same name: another hash.
  json other = l.doc;
  other["plays"]["push"]["intercept"] = other["plays"]["push"]["intercept"].get<double>() + 1.0;
  fs::create_directories(l.dir + "/other");
  write(l.dir + "/other/model.json", other.dump(2));
  fs::copy_file(l.dir + "/teams/learned.json", l.dir + "/other/learned.json",
                fs::copy_options::overwrite_existing);
  EXPECT_NE(with, hash("--home " + l.dir + "/other/learned.json"));
  // A team's resolved agents.* show the model's digest.
  const CliResult r = run_mslsim("config dump --team " + l.dir + "/teams/learned.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "corner_model_digest")) << r.out;
}

TEST(CliLearn, BadModelsAreExitTwoNamingThem) {
  const Learned& l = learned();
  const std::string dir = l.dir + "/bad";
  fs::create_directories(dir);
  auto play_with = [&](const std::string& model_text, const std::string& name) {
    write(dir + "/" + name, model_text);
    return run_mslsim("corners --episodes 1 --quiet --set agents.skill_selector.corner_model=" +
                      dir + "/" + name);
  };
  const std::string good = slurp(l.model);
  struct Case {
    std::string text, name, what;
  } cases[] = {
      {"{\"schema\": ", "malformed.json", "malformed.json"},
      {"{\"schema\": \"mslsim.corner_model/1\", \"schema\": \"x\"}", "twice.json", "twice"},
      {json{{"schema", "mslsim.corners/1"}}.dump(), "other.json", "not a corner model"},
      {[&] {
         json j = json::parse(good);
         j["features"][0] = "moon_phase";
         return j.dump();
       }(),
       "unknown.json", "'moon_phase' is not one this binary knows"},
      {[&] {
         json j = json::parse(good);
         std::swap(j["features"][0], j["features"][1]);
         return j.dump();
       }(),
       "order.json", "out of this binary's order"},
  };
  for (const Case& c : cases) {
    const CliResult r = play_with(c.text, c.name);
    EXPECT_EQ(r.exit_code, 2) << c.name << ": " << r.err;
    EXPECT_TRUE(contains(r.err, c.name) && contains(r.err, c.what)) << c.name << ": " << r.err;
  }
  const CliResult missing =
      run_mslsim("corners --episodes 1 --quiet --set agents.skill_selector.corner_model=" + dir +
                 "/none.json");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_TRUE(contains(missing.err, "none.json") && contains(missing.err, "cannot be read"))
      << missing.err;
}

TEST(CliLearn, LearningFromTheWrongResultsIsExitTwoWithNothingWritten) {
  const Learned& l = learned();
  const std::string only_push = tmp_path("learn/only_push.json");
  ASSERT_EQ(
      run_mslsim("corners --episodes 2 --strategy push --quiet --json " + only_push).exit_code, 0);
  const std::string model = tmp_path("learn/never.json");
  fs::remove(model);
  CliResult r = run_mslsim("learn corner-selector " + only_push + " -o " + model);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "only_push.json") && contains(r.err, "both forced plays")) << r.err;
  // A result without decision-time features (an older binary's).
  json old = json::parse(slurp(l.dir + "/train31.json"));
  for (auto& e : old["episode_results"]) e.erase("decision");
  write(tmp_path("learn/old.json"), old.dump());
  r = run_mslsim("learn corner-selector " + tmp_path("learn/old.json") + " -o " + model);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "old.json") && contains(r.err, "no decision-time features")) << r.err;
  // Not a result at all.
  r = run_mslsim("learn corner-selector " + l.model + " -o " + model);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "not a corners result")) << r.err;
  EXPECT_FALSE(fs::exists(model));
}

}  // namespace
}  // namespace mslsim::testing
