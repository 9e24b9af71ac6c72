// The match KPIs of matches/refbox/match_kpis.h on a worked timeline whose figures follow from
// its construction, and on the real excerpt against figures counted by an independent script
// (docs/refbox.md gives it).
#include <cmath>

#include <gtest/gtest.h>

#include "matches/refbox/match_kpis.h"

namespace mslsim::refbox {
namespace {

const std::string kExcerpt = std::string(MSLSIM_SOURCE_DIR) +
                             "/tests/matches/data/refbox/2016-07-03_TechUnited-Water_excerpt.zip";

TEST(MatchKpis, PercentileWorkedCases) {
  EXPECT_DOUBLE_EQ(percentile({4, 1, 3, 2}, 50), 2.5);
  EXPECT_NEAR(percentile({1, 2, 3, 4}, 90), 3.7, 1e-12);
  std::vector<double> v;
  for (int i = 1; i <= 101; ++i) v.push_back(i);
  EXPECT_DOUBLE_EQ(percentile(v, 99), 100.0);
  EXPECT_DOUBLE_EQ(percentile({}, 50), 0.0);
}

// Halves [0, 140] and [200, 320] s: 260 s. START..STOP: [1, 61], [75, 135], [205, 265]: 180 s in
// play. Kick-off A before the first half's command, throw-in B, kick-off B between the halves;
// a penalty after the end (a shoot-out): left out.
KpiSource worked() {
  KpiSource s;
  s.kind = "worked";
  s.names = {"Alpha", "Bravo"};
  using C = RefboxCode;
  s.events = {
      {-5, C::Kickoff, kTeamA},      {0, C::FirstHalf, kNoTeam},  {1, C::Start, kNoTeam},
      {61, C::Stop, kNoTeam},        {70, C::ThrowIn, kTeamB},    {75, C::Start, kNoTeam},
      {135, C::Stop, kNoTeam},       {140, C::HalfTime, kNoTeam}, {198, C::Kickoff, kTeamB},
      {200, C::SecondHalf, kNoTeam}, {205, C::Start, kNoTeam},    {265, C::Stop, kNoTeam},
      {300, C::GoalPlus, kTeamA},    {320, C::EndGame, kNoTeam},  {330, C::Penalty, kTeamB}};
  // 10 Hz from t = 5 to 30 s. A1 drives +x at 1 m/s from t = 5 to 15 (10 m), then jumps 20 m (a
  // relocalisation) and stands. A2 stands at (5, 0) with 5 mm of noise (below the moving speed).
  // Ball: A1 holds it at t = 10 (x = 5), A2 at t = 12 (a completed pass, 5 m... see below),
  // B1 at t = 20 at (2, 0): 3 m from A2, an intercepted pass of A.
  for (int k = 0; k <= 250; ++k) {
    const double t = 5.0 + 0.1 * k;
    TeamSample a, b;
    a.t = t;
    b.t = t + 0.05;
    RobotPose a1, a2, b1;
    a1.id = 1;
    a1.x = t <= 15.0 + 1e-9 ? t - 5.0 : 30.0;
    a1.ball_engaged = t >= 10.0 - 1e-9 && t < 10.05;
    a2.id = 2;
    a2.x = 10.0;
    a2.y = (k % 2) ? 0.005 : 0.0;
    a2.ball_engaged = t >= 12.0 - 1e-9 && t < 12.05;
    b1.id = 1;
    b1.x = 7.0;
    b1.ball_engaged = b.t >= 20.0 - 1e-9 && b.t < 20.1;
    a.robots = {a1, a2};
    b.robots = {b1};
    s.samples[0].push_back(a);
    s.samples[1].push_back(b);
  }
  return s;
}

TEST(MatchKpis, WorkedTimeline) {
  const nlohmann::json k = match_kpis(worked(), KpiOptions{});
  EXPECT_NEAR(k["halves_s"].get<double>(), 260.0, 1e-9);
  EXPECT_NEAR(k["in_play_s"].get<double>(), 180.0, 1e-9);
  EXPECT_NEAR(k["in_play_share"].get<double>(), 180.0 / 260.0, 1e-3);
  EXPECT_EQ(k["starts"], 3);
  EXPECT_EQ(k["stoppages"]["count"], 3);
  EXPECT_NEAR(k["stoppages"]["per_10_min"].get<double>(), 3 * 600.0 / 260.0, 1e-3);
  EXPECT_EQ(k["set_pieces"]["kickoff"]["count"], 2);
  EXPECT_EQ(k["set_pieces"]["throw_in"]["count"], 1);
  EXPECT_EQ(k["set_pieces"]["penalty"]["count"], 0);
  EXPECT_EQ(k["set_pieces_outside_match"], 1);
  EXPECT_NEAR(k["set_pieces"]["kickoff"]["per_10_min"].get<double>(), 2 * 600.0 / 260.0, 1e-3);
  const auto& a = k["teams"]["home"];
  const auto& b = k["teams"]["away"];
  EXPECT_EQ(a["name"], "Alpha");
  EXPECT_EQ(a["goals"], 1);
  EXPECT_EQ(a["set_pieces"]["kickoff"], 1);
  EXPECT_EQ(b["set_pieces"]["throw_in"], 1);
  // A1: 10 m driven, the jump left out; A2's 5 mm of noise at 10 Hz (0.05 m/s) is no driving
  // but is path: 250 steps of 5 mm.
  EXPECT_NEAR(a["robots"][0]["distance_m"].get<double>(), 10.0, 1e-6);
  EXPECT_EQ(a["robots"][0]["jumps_left_out"], 1);
  EXPECT_NEAR(a["robots"][0]["distance_1hz_m"].get<double>(), 10.0, 1e-6);
  EXPECT_NEAR(a["robots"][1]["distance_m"].get<double>(), 250 * 0.005, 1e-6);
  EXPECT_NEAR(a["speed_while_moving_m_s"]["p50"].get<double>(), 1.0, 1e-6);
  EXPECT_NEAR(a["speed_while_moving_m_s"]["p99"].get<double>(), 1.0, 1e-6);
  EXPECT_EQ(a["speed_while_moving_m_s"]["pairs"], 2 * 250 - 1);  // every step but the jump
  EXPECT_EQ(b["robots"][0]["distance_m"], 0.0);
  EXPECT_EQ(b["speed_while_moving_m_s"]["pairs"], 250);
  // Passes from ballEngaged: A1 -> A2 (5 m, completed), A2 -> B1 (3 m, intercepted).
  EXPECT_EQ(a["passes"], 2);
  EXPECT_EQ(a["passes_completed"], 1);
  EXPECT_EQ(b["passes"], 0);
  // Possession: A from t = 10 to the interception at 20.05, B from then to the last sample
  // (30.05): 10 s each, to a sample's spacing.
  EXPECT_NEAR(a["possession_s"].get<double>(), 10.05, 0.06);
  EXPECT_NEAR(b["possession_s"].get<double>(), 10.0, 0.06);
  EXPECT_TRUE(a["shots"].is_null());
}

TEST(MatchKpis, ThresholdsAreTheOptions) {
  KpiOptions o;
  o.moving_speed = 1.5;  // A1's 1 m/s is no longer moving
  const nlohmann::json k = match_kpis(worked(), o);
  EXPECT_EQ(k["teams"]["home"]["speed_while_moving_m_s"]["moving_share"], 0.0);
  o = KpiOptions{};
  o.jump_speed = 1000;  // the 20 m jump (200 m/s) is driven now
  const nlohmann::json j = match_kpis(worked(), o);
  EXPECT_NEAR(j["teams"]["home"]["robots"][0]["distance_m"].get<double>(), 30.0, 1e-6);
}

// The real excerpt: figures of an independent Python count over the raw files (docs/refbox.md):
// halves 724.132 s (1st, 2nd and both overtime halves), ball in play 227.289 s, 9 throw-ins,
// 5 free kicks, 2 goal kicks, 6 kick-offs, no corner, 2 goals (1 each), 22 STARTs and 22 STOPs
// from the first kick-off to the end of the second overtime half, 28 STARTs in the file; paths
// (samples at most 1 s apart, steps below 7 m/s) of Water's robots 1-5: 8.535, 7.589, 18.600,
// 8.809, 8.450 m, of Tech United's 2-6: 0.170, 0.509, 0.009, 0.118, 0.000 m.
TEST(MatchKpis, RealExcerptAgreesWithAnIndependentCount) {
  const nlohmann::json k = match_kpis(kpi_source(read_refbox_zip(kExcerpt)), KpiOptions{});
  EXPECT_NEAR(k["halves_s"].get<double>(), 724.132, 1e-3);
  EXPECT_NEAR(k["in_play_s"].get<double>(), 227.289, 1e-3);
  EXPECT_EQ(k["set_pieces"]["throw_in"]["count"], 9);
  EXPECT_EQ(k["set_pieces"]["free_kick"]["count"], 5);
  EXPECT_EQ(k["set_pieces"]["goal_kick"]["count"], 2);
  EXPECT_EQ(k["set_pieces"]["kickoff"]["count"], 6);
  EXPECT_EQ(k["set_pieces"]["corner"]["count"], 0);
  EXPECT_EQ(k["starts"], 22);
  EXPECT_EQ(k["stoppages"]["count"], 22);
  EXPECT_EQ(k["starts_all"], 28);
  EXPECT_EQ(k["teams"]["home"]["goals"], 1);
  EXPECT_EQ(k["teams"]["away"]["goals"], 1);
  EXPECT_EQ(k["teams"]["home"]["name"], "Tech Uni");
  const double water[] = {8.535, 7.589, 18.600, 8.809, 8.450};
  const double tue[] = {0.170, 0.509, 0.009, 0.118, 0.000};
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_NEAR(k["teams"]["away"]["robots"][i]["distance_m"].get<double>(), water[i], 2e-3) << i;
    EXPECT_NEAR(k["teams"]["home"]["robots"][i]["distance_m"].get<double>(), tue[i], 2e-3) << i;
  }
}

}  // namespace
}  // namespace mslsim::refbox
