// The configuration mechanism: strictness on every error path, and the schema's own rules.
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "matches/config/config.h"

namespace mslsim {
namespace {

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = std::string(MSLSIM_TEST_TMPDIR) + "/" + name;
  std::ofstream(path) << text;
  return path;
}

// Runs f, expects InputError, returns its message.
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError thrown";
  return {};
}

TEST(ConfigSchema, EveryKeyHasUnitSourceDocAndValidDefault) {
  ASSERT_FALSE(Config::schema().empty());
  for (const auto& k : Config::schema()) {
    EXPECT_FALSE(k.source.empty()) << k.key;
    EXPECT_FALSE(k.doc.empty()) << k.key;
    if (k.type == ConfigType::Number || k.type == ConfigType::Integer) {
      EXPECT_FALSE(k.unit.empty()) << k.key;
      const double d = k.default_value.get<double>();
      if (k.min) {
        EXPECT_GE(d, *k.min) << k.key;
      }
      if (k.max) {
        EXPECT_LE(d, *k.max) << k.key;
      }
    }
  }
}

TEST(ConfigSchema, KeysAreSortedAndUnique) {
  const auto& keys = Config::schema();
  for (std::size_t i = 1; i < keys.size(); ++i) EXPECT_LT(keys[i - 1].key, keys[i].key);
}

TEST(ConfigDefaults, ResolveToNestedJson) {
  const Config c = Config::defaults();
  const auto j = c.to_json();
  EXPECT_DOUBLE_EQ(j["corner"]["duration"].get<double>(), c.number("corner.duration"));
}

TEST(ConfigSet, AcceptsAValidValueAndChangesTheHash) {
  Config c = Config::defaults();
  const std::string before = c.hash();
  c.set("corner.duration=12.5");
  EXPECT_DOUBLE_EQ(c.number("corner.duration"), 12.5);
  EXPECT_NE(c.hash(), before);
  c.set("corner.duration=10");  // back to the default, spelled as an integer
  EXPECT_EQ(c, Config::defaults());
  EXPECT_EQ(c.hash(), before);
}

TEST(ConfigSet, UnknownKeySuggestsTheClosest) {
  Config c = Config::defaults();
  const std::string msg = error_of([&] { c.set("corner.durration=3"); });
  EXPECT_NE(msg.find("unknown configuration key 'corner.durration'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("did you mean 'corner.duration'"), std::string::npos) << msg;
}

TEST(ConfigSet, RightLeafUnderTheWrongSectionIsSuggested) {
  Config c = Config::defaults();
  const std::string msg = error_of([&] { c.set("match.duration=3"); });
  EXPECT_NE(msg.find("did you mean 'corner.duration'"), std::string::npos) << msg;
}

TEST(ConfigSet, FarOffKeyGetsNoSuggestion) {
  Config c = Config::defaults();
  const std::string msg = error_of([&] { c.set("zzzzzzzzzzzzzzzzzz.qqqqqqqqq=1"); });
  EXPECT_EQ(msg.find("did you mean"), std::string::npos) << msg;
}

TEST(ConfigSet, WrongTypeNamesKeyAndExpectation) {
  Config c = Config::defaults();
  const std::string msg = error_of([&] { c.set("corner.duration=fast"); });
  EXPECT_NE(msg.find("'corner.duration'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("expected a number"), std::string::npos) << msg;
  EXPECT_NE(error_of([&] { c.set("corner.duration=true"); }).find("expected a number"),
            std::string::npos);
  EXPECT_NE(error_of([&] { c.set("corner.duration=[1]"); }).find("expected a number"),
            std::string::npos);
}

TEST(ConfigSet, OutOfRangeNamesTheBound) {
  Config c = Config::defaults();
  const std::string low = error_of([&] { c.set("corner.duration=0.1"); });
  EXPECT_NE(low.find("must be >= 0.5"), std::string::npos) << low;
  const std::string high = error_of([&] { c.set("corner.duration=1000"); });
  EXPECT_NE(high.find("must be <= 120"), std::string::npos) << high;
  EXPECT_NE(error_of([&] { c.set("corner.duration=-1"); }).find("must be >="), std::string::npos);
}

TEST(ConfigSet, NanAndInfinityAreRejected) {
  Config c = Config::defaults();
  for (const char* v : {"nan", "NaN", "inf", "-inf", "Infinity", "1e999"}) {
    const std::string msg = error_of([&] { c.set(std::string("corner.duration=") + v); });
    EXPECT_TRUE(msg.find("NaN and infinity") != std::string::npos ||
                msg.find("must be <=") != std::string::npos)
        << v << ": " << msg;
  }
}

TEST(ConfigSet, MalformedAssignment) {
  Config c = Config::defaults();
  EXPECT_NE(error_of([&] { c.set("corner.duration"); }).find("expected dotted.key=value"),
            std::string::npos);
  EXPECT_NE(error_of([&] { c.set("=3"); }).find("expected dotted.key=value"), std::string::npos);
  EXPECT_NE(error_of([&] { c.set("corner=3"); }).find("unknown configuration key 'corner'"),
            std::string::npos);
}

TEST(ConfigSet, FailedSetChangesNothing) {
  Config c = Config::defaults();
  error_of([&] { c.set("corner.duration=-5"); });
  EXPECT_EQ(c, Config::defaults());
}

TEST(ConfigFile, NestedAndDottedKeysMerge) {
  Config c = Config::defaults();
  c.merge_file(write_file("good.json",
                          "{\n  // comments are allowed\n  \"corner\": {\"duration\": 7},\n"
                          "  \"log.rate_hz\": 5\n}\n"));
  EXPECT_DOUBLE_EQ(c.number("corner.duration"), 7.0);
  EXPECT_DOUBLE_EQ(c.number("log.rate_hz"), 5.0);
}

TEST(ConfigFile, UnknownKeyNamesFileAndLine) {
  Config c = Config::defaults();
  const std::string path = write_file("unknown.json",
                                      "{\n  \"corner\": {\n    \"duration\": 7,\n"
                                      "    \"durashun\": 8\n  }\n}\n");
  const std::string msg = error_of([&] { c.merge_file(path); });
  EXPECT_NE(msg.find("'corner.durashun'"), std::string::npos) << msg;
  EXPECT_NE(msg.find(path + "' line 4"), std::string::npos) << msg;
  EXPECT_NE(msg.find("did you mean 'corner.duration'"), std::string::npos) << msg;
  EXPECT_EQ(c, Config::defaults()) << "a bad file changes no value";
}

TEST(ConfigFile, WrongTypeNamesLine) {
  Config c = Config::defaults();
  const std::string path = write_file("type.json", "{\"log\": {\n\"rate_hz\": \"often\"\n}}\n");
  const std::string msg = error_of([&] { c.merge_file(path); });
  EXPECT_NE(msg.find("line 2"), std::string::npos) << msg;
  EXPECT_NE(msg.find("expected a number"), std::string::npos) << msg;
}

TEST(ConfigFile, SectionGivenAValue) {
  Config c = Config::defaults();
  const std::string msg =
      error_of([&] { c.merge_file(write_file("section.json", "{\"corner\": 3}")); });
  EXPECT_NE(msg.find("section 'corner'"), std::string::npos) << msg;
}

TEST(ConfigFile, KeyGivenAnObject) {
  Config c = Config::defaults();
  const std::string msg = error_of(
      [&] { c.merge_file(write_file("object.json", "{\"corner\": {\"duration\": {\"x\": 1}}}")); });
  EXPECT_NE(msg.find("got an object"), std::string::npos) << msg;
}

TEST(ConfigFile, MalformedJsonNamesLineAndColumn) {
  Config c = Config::defaults();
  const std::string path = write_file("broken.json", "{\n  \"corner\": {\"duration\": 7,,}\n}\n");
  const std::string msg = error_of([&] { c.merge_file(path); });
  EXPECT_NE(msg.find("line 2"), std::string::npos) << msg;
  EXPECT_NE(msg.find("malformed JSON"), std::string::npos) << msg;
}

TEST(ConfigFile, TruncatedAndMissingAndNotAnObject) {
  Config c = Config::defaults();
  EXPECT_NE(error_of([&] {
              c.merge_file(write_file("trunc.json", "{\"corner\": {\"dura"));
            }).find("malformed JSON"),
            std::string::npos);
  EXPECT_NE(error_of([&] { c.merge_file("/nonexistent/mslsim.json"); }).find("cannot be read"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              c.merge_file(write_file("array.json", "[1, 2]"));
            }).find("expected a JSON object"),
            std::string::npos);
  EXPECT_NE(error_of([&] { c.merge_file(write_file("empty.json", "")); }).find("malformed JSON"),
            std::string::npos);
}

TEST(ConfigJson, PrefixRestrictsTeamFiles) {
  Config c = Config::defaults();
  const std::string msg = error_of([&] {
    c.merge_json(nlohmann::json{{"duration", 3}}, "team 'x'", "log");
  });
  EXPECT_NE(msg.find("'log.duration'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("team 'x'"), std::string::npos) << msg;
}

TEST(ConfigAccess, ProgrammingErrorsAreNotInputErrors) {
  const Config c = Config::defaults();
  EXPECT_THROW(c.number("no.such.key"), std::logic_error);
  EXPECT_THROW(c.flag("corner.duration"), std::logic_error);
}

}  // namespace
}  // namespace mslsim

namespace mslsim {
namespace {
TEST(ConfigFile, OverflowingNumberIsAnInputError) {
  Config c = Config::defaults();
  const std::string path = std::string(MSLSIM_TEST_TMPDIR) + "/overflow.json";
  std::ofstream(path) << "{\"corner\": {\"duration\": 1e999}}";
  EXPECT_THROW(c.merge_file(path), InputError);
}
}  // namespace
}  // namespace mslsim

namespace mslsim {
namespace {
TEST(ConfigExplicit, TracksWhatWasSetButNotForEquality) {
  Config c = Config::defaults();
  EXPECT_TRUE(c.explicit_keys().empty());
  c.set("corner.duration=10");  // the default value, but set explicitly
  EXPECT_EQ(c.explicit_keys().count("corner.duration"), 1u);
  EXPECT_EQ(c, Config::defaults());
}

TEST(Config, ValidateChecksAsSetValueDoes) {
  Config c = Config::defaults();
  EXPECT_NO_THROW(Config::validate("agents.set_play.corner_receiver_dist", 3.5, "test"));
  for (const auto& [key, value] : std::vector<std::pair<std::string, nlohmann::json>>{
           {"agents.set_play.corner_receiver_dist", 0.0},  // min exclusive
           {"agents.set_play.corner_receiver_x", 11.0},    // above max
           {"agents.set_play.corner_receiver_x", "wide"},  // not a number
           {"agents.set_play.no_such_key", 1.0}}) {
    std::string a, b;
    try {
      Config::validate(key, value, "test");
    } catch (const InputError& e) {
      a = e.what();
    }
    try {
      c.set_value(key, value, "test");
    } catch (const InputError& e) {
      b = e.what();
    }
    EXPECT_FALSE(a.empty()) << key;
    EXPECT_EQ(a, b) << key;
  }
}

}  // namespace
}  // namespace mslsim

namespace mslsim {
namespace {

// "default_from": an agents' rule distance follows the referee's key unless set itself; a team
// may still set its own (the explicit value wins whatever the referee's changes to after).
TEST(ConfigFollow, AKeyFollowsItsSourceUnlessSetItself) {
  Config c = Config::defaults();
  EXPECT_DOUBLE_EQ(c.number("agents.set_play.opponent_distance"),
                   c.number("referee.opponent_distance"));
  c.set("referee.opponent_distance=4");
  EXPECT_DOUBLE_EQ(c.number("agents.set_play.opponent_distance"), 4.0);
  EXPECT_FALSE(c.explicit_keys().contains("agents.set_play.opponent_distance"));
  c.set("agents.set_play.opponent_distance=3.5");
  c.set("referee.opponent_distance=5");
  EXPECT_DOUBLE_EQ(c.number("agents.set_play.opponent_distance"), 3.5);
  // The dump carries the followed value, so the hash tells the two apart.
  Config d = Config::defaults();
  d.set("referee.kick_limit=9");
  EXPECT_DOUBLE_EQ(d.to_json()["agents"]["set_play"]["kick_limit"].get<double>(), 9.0);
  EXPECT_NE(d.hash(), Config::defaults().hash());
}

// Every follower has its source's default, and accepts every value its source accepts (so that
// no referee setting is refused for an agents' key that merely follows it).
TEST(ConfigFollow, FollowersShareTheDefaultAndTheRangeOfTheirSource) {
  int n = 0;
  for (const ConfigKey& k : Config::schema()) {
    if (k.default_from.empty()) continue;
    ++n;
    const ConfigKey* from = Config::find_key(k.default_from);
    ASSERT_NE(from, nullptr) << k.key;
    EXPECT_EQ(from->type, k.type) << k.key;
    EXPECT_EQ(from->default_value, k.default_value) << k.key;
    EXPECT_TRUE(from->default_from.empty()) << k.key;
    if (k.min) {
      ASSERT_TRUE(from->min) << k.key;
      EXPECT_LE(*k.min, *from->min) << k.key;
      if (*k.min == *from->min) {
        EXPECT_LE(k.min_exclusive, from->min_exclusive) << k.key;
      }
    }
    if (k.max) {
      ASSERT_TRUE(from->max) << k.key;
      EXPECT_GE(*k.max, *from->max) << k.key;
      if (*k.max == *from->max) {
        EXPECT_LE(k.max_exclusive, from->max_exclusive) << k.key;
      }
    }
  }
  EXPECT_GE(n, 8);  // the rule distances and times, the standstill, the goalkeeper's id
}

}  // namespace
}  // namespace mslsim
