// The corner batch (matches/corner_batch.h): results independent of the thread count, both
// forced strategies real and auto at least as good, bad input named.
#include <gtest/gtest.h>

#include <algorithm>

#include "matches/corner_batch.h"
#include "tests/matches/corner_test_requests.h"

namespace mslsim {
namespace {

using testing::without_timing;
using testing::small_corner_request;

TEST(CornerBatch, ThreadCountDoesNotChangeTheResult) {
  CornerRequest one = small_corner_request(6);
  one.threads = 1;
  CornerRequest two = one;
  two.threads = 2;
  nlohmann::json a = without_timing(run_corners(one)), b = without_timing(run_corners(two));
  EXPECT_EQ(a, b);
}

// Issue 6: both forced strategies are real (each scores in some corners and fails in others),
// and the selector, choosing between them corner by corner, scores at least as often as the
// better of the two on the same paired corners.
TEST(CornerBatch, BothForcedStrategiesAreRealAndAutoDoesAtLeastAsWell) {
  CornerRequest r;
  r.config = Config::defaults();
  r.seed = 1;
  r.episodes = 300;
  r.threads = 0;
  const nlohmann::json result = run_corners(r);
  const auto goals = [&](const char* s) { return result["strategies"][s]["goals"].get<int>(); };
  for (const char* forced : {"push", "handle"}) {
    EXPECT_GT(goals(forced), 0) << forced;
    EXPECT_LT(goals(forced), r.episodes) << forced;
  }
  EXPECT_GE(goals("auto"), std::max(goals("push"), goals("handle")))
      << "push " << goals("push") << ", handle " << goals("handle") << ", auto " << goals("auto");
}

TEST(CornerBatch, BadInputIsNamed) {
  CornerRequest r = small_corner_request(1);
  r.home = "no_such_team";
  EXPECT_THROW(run_corners(r), InputError);
  EXPECT_THROW(run_corners(small_corner_request(-1)), InputError);
}

}  // namespace
}  // namespace mslsim
