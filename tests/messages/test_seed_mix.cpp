// The one seed mixer (messages/seed_mix.h) against splitmix64's published reference sequence, and
// the streams built on it against the values they had before they shared it.
#include <gtest/gtest.h>

#include "engine/random_stream.h"
#include "messages/seed_mix.h"

namespace mslsim {
namespace {

// splitmix64 seeded with 0 (Steele, Lea, Flood 2014; the reference implementation's first outputs).
TEST(SeedMix, IsSplitmix64) {
  std::uint64_t state = 0;
  EXPECT_EQ(mix64(state += kGoldenGamma), 0xE220A8397B1DCDAFULL);
  EXPECT_EQ(mix64(state += kGoldenGamma), 0x6E789E6AA1B965F4ULL);
  EXPECT_EQ(mix64(state += kGoldenGamma), 0x06C45D188009454FULL);
  engine::RandomStream r(0);
  EXPECT_EQ(r.next_u64(), 0xE220A8397B1DCDAFULL);
  EXPECT_EQ(r.next_u64(), 0x6E789E6AA1B965F4ULL);
}

// The engine's per-stream seeds as they were before the mixer was shared (recorded values).
TEST(SeedMix, TheEnginesStreamSeedsAreUnchanged) {
  EXPECT_EQ(engine::derive_stream_seed(1, 0, engine::kStreamImpacts), 0xF77CBB64AAE4A0BCULL);
  EXPECT_NE(engine::derive_stream_seed(1, 0, engine::kStreamImpacts),
            engine::derive_stream_seed(1, 1, engine::kStreamImpacts));
}

TEST(SeedMix, TheTeamsKeysDiffer) {
  EXPECT_EQ(team_key(Team::Home), 0x9E3779B97F4A7C15ULL);
  EXPECT_EQ(team_key(Team::Away), 0xC2B2AE3D27D4EB4FULL);
}

}  // namespace
}  // namespace mslsim
