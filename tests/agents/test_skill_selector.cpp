#include <gtest/gtest.h>

#include "agents/skill_selector.h"
#include "test_random.h"

using namespace mslsim::agents;

namespace {
// Every skill weighted 1: the rankings alone decide (the default team weighs the push 0.5).
SkillSelectorParams equal_weights() {
  SkillSelectorParams p;
  p.weights.fill(1.0);
  return p;
}

SkillValues only(double shoot, double push) {
  SkillValues v{};
  v[static_cast<int>(Skill::Shoot)] = shoot;
  v[static_cast<int>(Skill::Push)] = push;
  return v;
}
}  // namespace

TEST(SkillSelector, HighestWeightedRankingWins) {
  SkillSelector s(equal_weights());
  const auto c = s.select(only(0.3, 0.6));
  ASSERT_TRUE(c);
  EXPECT_EQ(c->skill, Skill::Push);
  EXPECT_TRUE(c->changed);
  EXPECT_DOUBLE_EQ(c->rankings[static_cast<int>(Skill::Shoot)], 0.3);
}

TEST(SkillSelector, DoesNotFlipWithinTheHysteresis) {
  SkillSelector s(equal_weights());  // hysteresis 0.1
  ASSERT_EQ(s.select(only(0.50, 0.45))->skill, Skill::Shoot);
  test::Noise n(3);
  int changes = 0;
  for (int k = 0; k < 1000; ++k) {
    // Rankings wander; they never differ by more than 0.09 either way.
    const double a = n.uniform(0.40, 0.60);
    const double b = a + n.uniform(-0.09, 0.09);
    const auto c = s.select(only(a, b));
    if (c->changed) ++changes;
  }
  EXPECT_EQ(changes, 0);
  EXPECT_EQ(*s.current(), Skill::Shoot);
  // Beaten by more than the hysteresis: switches, and the decision carries both rankings.
  const auto c = s.select(only(0.40, 0.55));
  EXPECT_EQ(c->skill, Skill::Push);
  EXPECT_TRUE(c->changed);
  EXPECT_EQ(c->previous, Skill::Shoot);
  EXPECT_DOUBLE_EQ(c->weighted[static_cast<int>(Skill::Shoot)], 0.40);
}

TEST(SkillSelector, ALargerPushWeightMakesItChoosePush) {
  auto p = SkillSelectorParams{};
  SkillSelector plain(p);
  EXPECT_EQ(plain.select(only(0.7, 0.5))->skill, Skill::Shoot);
  p.weights[static_cast<int>(Skill::Push)] = 2.0;  // 0.5 x 2 = 1.0 > 0.7
  SkillSelector keen(p);
  EXPECT_EQ(keen.select(only(0.7, 0.5))->skill, Skill::Push);
  p.weights[static_cast<int>(Skill::Push)] = 0.0;  // push-averse: never
  SkillSelector averse(p);
  EXPECT_EQ(averse.select(only(0.01, 1.0))->skill, Skill::Shoot);
}

TEST(SkillSelector, AnImpossibleCurrentSkillIsDropped) {
  SkillSelector s(SkillSelectorParams{});
  EXPECT_EQ(s.select(only(0.5, 0.45))->skill, Skill::Shoot);
  // Shooting became impossible (hard condition): push takes over despite the hysteresis.
  EXPECT_EQ(s.select(only(0.0, 0.05))->skill, Skill::Push);
  EXPECT_FALSE(s.select(only(0.0, 0.0)).has_value());
}
