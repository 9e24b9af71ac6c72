// The corner batches' command-line values (tools/corner_options.h): a shard K/N and a strategy
// list, with bad input named.
#include <gtest/gtest.h>

#include "matches/config/config.h"
#include "tools/corner_options.h"

namespace mslsim::tools {
namespace {

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CornerOptions, ShardIsKOfN) {
  EXPECT_EQ(parse_shard("2/5").index, 2);
  EXPECT_EQ(parse_shard("2/5").count, 5);
  EXPECT_EQ(parse_shard("1/1").count, 1);
  for (const char* bad : {"0/2", "3/2", "1-2", "a/b", "1/", "/2", "1/2x", "-1/2", ""}) {
    const std::string m = message_of([&] { parse_shard(bad); });
    EXPECT_NE(m.find("--shard"), std::string::npos) << bad << ": " << m;
  }
}

TEST(CornerOptions, StrategiesInTheOrderGiven) {
  using agents::CornerStrategy;
  EXPECT_EQ(parse_corner_strategies({"auto", "push"}),
            (std::vector{CornerStrategy::Auto, CornerStrategy::Push}));
  EXPECT_EQ(parse_corner_strategies({"handle"}), std::vector{CornerStrategy::Handle});
  EXPECT_NE(message_of([] { parse_corner_strategies({"kick"}); }).find("'kick'"),
            std::string::npos);
  EXPECT_NE(message_of([] {
              parse_corner_strategies({"push", "push"});
            }).find("twice"),
            std::string::npos);
}

}  // namespace
}  // namespace mslsim::tools
