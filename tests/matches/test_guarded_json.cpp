// The guarded JSON reader (matches/config/guarded_json.h): every edge of its contract, each
// against the rule it states (docs/robustness.md), not against the parser's own output.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "matches/config/guarded_json.h"

namespace mslsim {
namespace {

using nlohmann::json;

std::string nested_arrays(std::size_t depth) {
  return std::string(depth, '[') + std::string(depth, ']');
}

std::string nested_objects(std::size_t depth) {
  std::string s;
  for (std::size_t i = 0; i < depth; ++i) s += "{\"k\":";
  s += "1";
  s += std::string(depth, '}');
  return s;
}

// The refusal's message, or "" when the text is read.
std::string refusal(const std::string& text, const JsonReadOptions& options = {}) {
  try {
    read_guarded_json(text, "file 'x.json'", options);
    return "";
  } catch (const InputError& e) {
    return e.what();
  }
}

TEST(GuardedJson, ReadsWhatJsonParseReads) {
  const std::string text = R"({"a":[1,2.5,-3,true,null,"s",{"b":{}}],"c":18446744073709551615})";
  EXPECT_EQ(read_guarded_json(text, "t"), json::parse(text));
  EXPECT_EQ(read_guarded_json("7", "t"), 7);
  EXPECT_EQ(read_guarded_json("  \"x\" \n", "t"), "x");
}

TEST(GuardedJson, DepthLimitIs256Containers) {
  EXPECT_EQ(refusal(nested_arrays(255)), "");
  EXPECT_EQ(refusal(nested_arrays(256)), "");
  EXPECT_NE(refusal(nested_arrays(257)).find("nested deeper than 256 levels"), std::string::npos);
  EXPECT_EQ(refusal(nested_objects(256)), "");
  const std::string deep = refusal(nested_objects(257));
  EXPECT_EQ(deep.rfind("file 'x.json': nested deeper than 256 levels", 0), 0U) << deep;
  EXPECT_NE(deep.find("(at 'k.k.k.k.k.k.k.k... (256 levels)')"), std::string::npos)
      << "names the key path: " << deep;
}

TEST(GuardedJson, HundredThousandDeepIsRefusedNotACrash) {
  EXPECT_NE(refusal(nested_arrays(100000)).find("deeper than 256"), std::string::npos);
  EXPECT_NE(refusal(nested_objects(100000)).find("deeper than 256"), std::string::npos);
  EXPECT_NE(refusal(std::string(100000, '[')).find("deeper than 256"), std::string::npos)
      << "unclosed too";
}

TEST(GuardedJson, ACallerMayAskForLessDepth) {
  EXPECT_EQ(refusal("[[1]]", {.max_depth = 2}), "");
  EXPECT_NE(refusal("[[[1]]]", {.max_depth = 2}).find("deeper than 2"), std::string::npos);
}

TEST(GuardedJson, DuplicateKeysAreRefusedAtTopLevelAndNested) {
  const std::string top = refusal(R"({"impact":{"e_n":0.6},"impact":{"e_t":0.7}})");
  EXPECT_EQ(top, "file 'x.json': duplicate key 'impact' at the top level");
  const std::string nested = refusal(R"({"impact":{"e_n":0.6,"e_n":0.7}})");
  EXPECT_EQ(nested, "file 'x.json': duplicate key 'e_n' in 'impact'");
  const std::string in_array = refusal(R"({"rows":[{"a":1},{"a":1,"a":2}]})");
  EXPECT_EQ(in_array, "file 'x.json': duplicate key 'a' in 'rows[1]'");
  EXPECT_EQ(refusal(R"({"a":{"x":1},"b":{"x":1}})"), "")
      << "one key in two objects is no duplicate";
  EXPECT_EQ(refusal(R"([{"x":1},{"x":2}])"), "");
}

TEST(GuardedJson, NumbersPastADoubleAreRefused) {
  EXPECT_EQ(read_guarded_json("1e308", "t").get<double>(), 1e308);
  EXPECT_EQ(read_guarded_json("-1e308", "t").get<double>(), -1e308);
  const std::string big = refusal("{\"a\": 1e309}");
  EXPECT_NE(big.find("'1e309' at line 1 column"), std::string::npos) << big;
  EXPECT_NE(big.find("does not fit a double"), std::string::npos) << big;
  EXPECT_NE(refusal("[-1e309]").find("'-1e309'"), std::string::npos);
  std::string digits(401, '0');
  digits.front() = '1';
  EXPECT_NE(refusal(digits).find("does not fit a double"), std::string::npos)
      << "a 401-digit integer is past a double too";
}

TEST(GuardedJson, NaNAndInfinityLiteralsAreNotJson) {
  for (const char* text : {"NaN", "[nan]", "{\"a\":Infinity}", "-Infinity"})
    EXPECT_NE(refusal(text).find("malformed JSON at line 1"), std::string::npos) << text;
}

TEST(GuardedJson, TruncatedAndEmptyInputNameWhere) {
  const std::string cut = refusal("{\n  \"a\": [1, 2");
  EXPECT_EQ(cut.rfind("file 'x.json': malformed JSON at line 2", 0), 0U) << cut;
  EXPECT_EQ(refusal(""), "file 'x.json': malformed JSON: empty, no value");
  EXPECT_NE(refusal("   \n").find("malformed JSON"), std::string::npos);
  EXPECT_NE(refusal("{} {}").find("malformed JSON at line 1"), std::string::npos)
      << "one document only";
}

TEST(GuardedJson, AByteOrderMarkIsSkipped) {
  EXPECT_EQ(read_guarded_json("\xEF\xBB\xBF{\"a\":1}", "t"), json({{"a", 1}}));
  EXPECT_NE(refusal("\xEF\xBB{\"a\":1}").find("malformed JSON"), std::string::npos) << "half a BOM";
}

TEST(GuardedJson, CommentsOnlyWhenAsked) {
  EXPECT_NE(refusal("{\"a\":1 // one\n}").find("malformed JSON"), std::string::npos);
  EXPECT_EQ(read_guarded_json("{\"a\":1 // one\n}", "t", {.comments = true}), json({{"a", 1}}));
}

TEST(GuardedJson, IsGuardedJsonSaysWithoutThrowing) {
  EXPECT_TRUE(is_guarded_json("{}"));
  EXPECT_FALSE(is_guarded_json(nested_arrays(300)));
  EXPECT_FALSE(is_guarded_json("{\"a\":1,\"a\":1}"));
}

// Property: any JSON document written by nlohmann (no duplicates by construction, depth under the
// limit) reads back as itself.
TEST(GuardedJson, RoundTripsRandomDocuments) {
  std::uint64_t state = 12345;
  auto next = [&] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return state >> 33;
  };
  for (int n = 0; n < 300; ++n) {
    json doc = json::object();
    json* at = &doc;
    const std::size_t depth = 1 + next() % 40;
    for (std::size_t d = 0; d < depth; ++d) {
      (*at)["n"] = static_cast<double>(next() % 1000) / 7.0;
      (*at)["s"] = std::to_string(next());
      (*at)["a"] =
          json::array({static_cast<std::int64_t>(next()) - (1LL << 30), nullptr, d % 2 == 0});
      at = &((*at)["child"] = json::object());
    }
    EXPECT_EQ(read_guarded_json(doc.dump(), "t"), doc);
  }
}

}  // namespace
// An array read element by element (read_guarded_json_array): each element whole and in order,
// the same refusals with the depth counted from the array, another top-level value refused, and a
// text cut off after whole elements kept up to the cut.
TEST(GuardedJsonArray, GivesEachElementInOrderAndRefusesAsTheWholeReaderDoes) {
  std::vector<nlohmann::json> got;
  const auto keep = [&](nlohmann::json&& e, std::size_t i) {
    EXPECT_EQ(i, got.size());
    got.push_back(std::move(e));
  };
  const auto r = read_guarded_json_array(R"([1, {"a": [2, null]}, "x", [], {}])", "f", keep);
  EXPECT_FALSE(r.truncated);
  EXPECT_EQ(r.elements, 5u);
  EXPECT_EQ(nlohmann::json(got), nlohmann::json::parse(R"([1, {"a": [2, null]}, "x", [], {}])"));
  const auto refused = [&](const std::string& text) {
    try {
      read_guarded_json_array(text, "entry 'e'", [](nlohmann::json&&, std::size_t) {});
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(refused(R"([{"t": 1, "t": 2}])").find("entry 'e': duplicate key 't'"),
            std::string::npos);
  EXPECT_NE(refused("[1e309]").find("does not fit a double"), std::string::npos);
  // The array and 255 containers inside it are 256 levels: read; one more is refused.
  const auto in_array = [](std::size_t depth) {
    std::string s(1, '[');
    s.append(nested_arrays(depth)).push_back(']');
    return s;
  };
  EXPECT_EQ(refused(in_array(255)), "");
  EXPECT_NE(refused(in_array(256)).find("nested deeper than 256"), std::string::npos);
  EXPECT_NE(refused(R"({"a": 1})").find("not a JSON array"), std::string::npos);
  EXPECT_NE(refused("7").find("not a JSON array"), std::string::npos);
  EXPECT_NE(refused("[1, }").find("malformed JSON"), std::string::npos) << "not a cut: an error";
  EXPECT_NE(refused("[").find("malformed JSON"), std::string::npos) << "no whole element";
}

TEST(GuardedJsonArray, ATextCutAfterWholeElementsKeepsThem) {
  std::size_t n = 0;
  const auto count = [&](nlohmann::json&&, std::size_t) { ++n; };
  const auto r = read_guarded_json_array(R"([{"a": 1}, {"b": [1, 2, {"c": )", "f", count);
  EXPECT_TRUE(r.truncated);
  EXPECT_EQ(n, 1u);
  EXPECT_EQ(r.elements, 1u);
  n = 0;  // cut inside a number, a string and a key, with no space before the cut
  for (const char* cut :
       {R"([{"a": 1}, {"b": 12)", R"([{"a": 1}, {"b": "tex)", R"([{"a": 1}, {"b)"}) {
    EXPECT_TRUE(read_guarded_json_array(cut, "f", count).truncated) << cut;
  }
  EXPECT_EQ(n, 3u);
}

}  // namespace mslsim
