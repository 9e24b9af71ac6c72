// The space `mslsim tune` searches (matches/corners/tune_space.h): --param KEY=LO:HI read and
// checked against the schema (a worked example per rule), integer keys rounded, and a point
// applied exactly as --set applies it.
#include <gtest/gtest.h>

#include <string>

#include "matches/corners/tune_space.h"

namespace mslsim {
namespace {

using nlohmann::json;

std::string refusal(const std::string& text) {
  try {
    parse_tune_param(text, "--param");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(TuneSpace, ReadsKeyAndBounds) {
  const TuneParam p = parse_tune_param("agents.skill_selector.weights.push=0.1:2.5", "--param");
  EXPECT_EQ(p.key, "agents.skill_selector.weights.push");
  EXPECT_DOUBLE_EQ(p.lo, 0.1);
  EXPECT_DOUBLE_EQ(p.hi, 2.5);
  EXPECT_FALSE(p.integer);
  const TuneParam scoped =
      parse_tune_param("home.agents.skill_selector.weights.push=0:1", "--param");
  EXPECT_EQ(scoped.key, "home.agents.skill_selector.weights.push");
  EXPECT_TRUE(parse_tune_param("agents.skill_selector.goal_samples=3:20", "--param")
                  .integer);  // "type": "integer"
}

TEST(TuneSpace, BadRangesAndKeysAreRefusedNamingThem) {
  // LO > HI, and an empty range.
  EXPECT_TRUE(has(refusal("agents.skill_selector.weights.push=2:1"), "expected LO < HI"))
      << refusal("agents.skill_selector.weights.push=2:1");
  EXPECT_TRUE(has(refusal("agents.skill_selector.weights.push=1:1"), "expected LO < HI"));
  // Not a number key: a string and a bool of the schema.
  EXPECT_TRUE(has(refusal("agents.set_play.corner_decide=0:1"),
                  "agents.set_play.corner_decide is not a number key"));
  // Outside the schema's range (weights.push: 0..100; lambda_max: 0..1).
  EXPECT_TRUE(has(refusal("agents.skill_selector.weights.push=-1:1"), "within the schema's"));
  EXPECT_TRUE(has(refusal("agents.push.ranking.dist.lambda_max=0.2:1.5"), "within the schema's"));
  // An exclusive minimum (zero_at > 0): 0 is outside.
  EXPECT_TRUE(has(refusal("agents.push.ranking.dist.zero_at=0:10"), "within the schema's"));
  // Malformed text and unknown keys.
  EXPECT_TRUE(has(refusal("agents.skill_selector.weights.push=0.1"), "expected KEY=LO:HI"));
  EXPECT_TRUE(has(refusal("agents.skill_selector.weights.push"), "expected KEY=LO:HI"));
  EXPECT_TRUE(has(refusal("agents.skill_selector.weights.push=a:1"), "'a' is not a finite number"));
  EXPECT_TRUE(
      has(refusal("agents.skill_selector.weights.push=0:nan"), "'nan' is not a finite number"));
  EXPECT_TRUE(has(refusal("agents.skill_selector.weights.psh=0:1"),
                  "agents.skill_selector.weights.push"));  // did you mean
  // An integer key whose range rounds to one value.
  EXPECT_TRUE(has(refusal("agents.skill_selector.goal_samples=3.1:3.4"), "takes one value"));
  EXPECT_THROW(check_tune_space({}), InputError);
  const TuneParam p = parse_tune_param("agents.skill_selector.weights.push=0:1", "--param");
  EXPECT_THROW(check_tune_space({p, p}), InputError);
}

TEST(TuneSpace, IntegerKeysRoundAndNumbersStayAsTheyAre) {
  const TuneParam n = parse_tune_param("agents.skill_selector.weights.push=0:2", "--param");
  const TuneParam i = parse_tune_param("agents.skill_selector.goal_samples=2:20", "--param");
  EXPECT_EQ(tune_value(n, 0.8333333333333334), json(0.8333333333333334));
  EXPECT_EQ(tune_value(i, 6.5), json(7));  // halves away from zero
  EXPECT_EQ(tune_value(i, 6.49), json(6));
  EXPECT_TRUE(tune_value(i, 11.0).is_number_integer());
  const json point = tune_point({n, i}, {1.25, 8.6});
  EXPECT_EQ(point, (json{{"agents.skill_selector.weights.push", 1.25},
                         {"agents.skill_selector.goal_samples", 9}}));
}

// Applying a point is --set KEY=V: the same configuration, and the same for one team's key.
TEST(TuneSpace, APointIsAppliedAsSetWould) {
  Config a = Config::defaults(), b = Config::defaults();
  apply_tune_point(a, {{"agents.skill_selector.weights.push", 1.25},
                       {"home.agents.skill_selector.goal_samples", 9}});
  b.set("agents.skill_selector.weights.push=1.25");
  b.set("home.agents.skill_selector.goal_samples=9");
  EXPECT_TRUE(a == b);
  EXPECT_EQ(a.hash(), b.hash());
}

}  // namespace
}  // namespace mslsim
