// The match loop's tick observer (matches/match/match_loop.h, the benchmark's phase timer): told of
// every tick and of its six phases in order, and the play is the same with or without one.
#include <gtest/gtest.h>

#include <vector>

#include "matches/match/match_loop.h"
#include "matches/config/team_file.h"

namespace mslsim {
namespace {

struct Recorder final : TickObserver {
  void tick_begins() override { calls.push_back(-1); }
  void phase_ends(TickPhase p) override { calls.push_back(static_cast<int>(p)); }
  std::vector<int> calls;
};

MatchSpec spec() {
  const Config c = Config::defaults();
  return {c, 3, 0, load_team("thesis2013", c), load_team("thesis2013", c)};
}

TEST(TickObserver, SeesEveryTickAndItsPhasesInOrder) {
  MatchLoop loop(spec());
  Recorder r;
  loop.begin_match();
  loop.set_tick_observer(&r);
  constexpr int kTicks = 50;
  for (int i = 0; i < kTicks; ++i) loop.tick();
  ASSERT_EQ(r.calls.size(), static_cast<std::size_t>(kTicks * (1 + kTickPhaseCount)));
  for (std::size_t i = 0; i < r.calls.size(); ++i)
    EXPECT_EQ(r.calls[i], static_cast<int>(i % (1 + kTickPhaseCount)) - 1) << i;
  loop.set_tick_observer(nullptr);
  loop.tick();
  EXPECT_EQ(r.calls.size(), static_cast<std::size_t>(kTicks * (1 + kTickPhaseCount)));
}

TEST(TickObserver, ThePlayIsTheSameWithOne) {
  MatchLoop watched(spec()), plain(spec());
  Recorder r;
  watched.set_tick_observer(&r);
  watched.begin_match();
  plain.begin_match();
  for (int i = 0; i < 2000; ++i) {
    watched.tick();
    plain.tick();
  }
  EXPECT_EQ(watched.world().state_hash(), plain.world().state_hash());
}

TEST(TickPhase, NamesAreTheBenchmarksKeys) {
  const char* names[kTickPhaseCount] = {"observation", "agents_home", "agents_away",
                                        "engine_step", "referee",     "logging"};
  for (int p = 0; p < kTickPhaseCount; ++p)
    EXPECT_EQ(to_string(static_cast<TickPhase>(p)), names[p]);
}

}  // namespace
}  // namespace mslsim
