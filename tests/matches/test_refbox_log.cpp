// Reading RefBox match-log zips (matches/refbox/refbox_log.h): both event-line layouts, each
// team's frame turned into the global one, real files' quirks repaired and counted, and only
// what cannot be read refused. Expectations are worked by hand from the lines and files below
// or counted from the real excerpt with an independent script (docs/refbox.md).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "matches/config/config.h"
#include "matches/refbox/refbox_events.h"
#include "matches/refbox/refbox_log.h"
#include "matches/refbox/zip_archive.h"

namespace mslsim::refbox {
namespace {

const std::string kExcerpt = std::string(MSLSIM_SOURCE_DIR) +
                             "/tests/matches/data/refbox/2016-07-03_TechUnited-Water_excerpt.zip";

std::string tmp(const std::string& name) {
  return std::string(MSLSIM_TEST_TMPDIR) + "/refbox_log_" + name;
}

TEST(RefboxEvents, Reads2016Layout) {
  const EventLines ev = parse_event_lines(
      "New BaseStation @ 172.16.63.114\n"
      "1467554130955,00:30(00:20),1st Half - STOP,T,CYAN Throw In\n"
      "1467554701428,00:57(00:24),2nd Half - STOP,a,MAGENTA Goal+\n"
      "1467554137690,00:37(00:20),1st Half,s,START\n"
      "ERR Another team connecting\n");
  ASSERT_EQ(ev.lines.size(), 3U);
  EXPECT_EQ(ev.skipped, 2);
  EXPECT_EQ(ev.layout_2016, 3);
  EXPECT_EQ(ev.lines[0].epoch_ms, 1467554130955);
  EXPECT_EQ(ev.lines[0].code, RefboxCode::ThrowIn);
  EXPECT_EQ(ev.lines[0].team, kTeamA);
  EXPECT_EQ(ev.lines[0].game_state, "1st Half - STOP");
  EXPECT_EQ(ev.lines[1].code, RefboxCode::GoalPlus);
  EXPECT_EQ(ev.lines[1].team, kTeamB);
  EXPECT_EQ(ev.lines[2].code, RefboxCode::Start);
  EXPECT_EQ(ev.lines[2].team, kNoTeam);
}

TEST(RefboxEvents, ReadsTodaysLayoutWithRobotAndTeamField) {
  const EventLines ev = parse_event_lines(
      "1700000000000,12:00(11:40),2nd Half - STOP,Corner,MAGENTA\n"
      "1700000001000,12:01(11:40),2nd Half - STOP,Yellow Card,robotID:4,CYAN\n"
      "1700000002000,12:02(11:40),2nd Half,START,\n"
      "1700000003000,12:03(11:40),2nd Half - STOP,Freekick,Water\n",
      {"Tech Uni", "TUE"}, {"Water", "WTR"});
  ASSERT_EQ(ev.lines.size(), 4U);
  EXPECT_EQ(ev.layout_today, 4);
  EXPECT_EQ(ev.lines[0].code, RefboxCode::Corner);
  EXPECT_EQ(ev.lines[0].team, kTeamB);
  EXPECT_EQ(ev.lines[1].code, RefboxCode::YellowCard);
  EXPECT_EQ(ev.lines[1].robot, 4);
  EXPECT_EQ(ev.lines[1].team, kTeamA);
  EXPECT_EQ(ev.lines[2].team, kNoTeam);
  EXPECT_EQ(ev.lines[3].team, kTeamB);  // named by the team's name
}

TEST(RefboxEvents, WrittenLineReadsBack) {
  EventLine e;
  e.epoch_ms = 1467554000000;
  e.gametime = clock_text(75.9) + "(" + clock_text(61.2) + ")";
  e.game_state = "1st Half - STOP";
  e.code = RefboxCode::GoalKick;
  e.description = std::string(description_of(e.code));
  e.team = kTeamB;
  e.robot = 3;
  const std::string line = format_event_line(e);
  EXPECT_EQ(line, "1467554000000,01:15(01:01),1st Half - STOP,Goalkick,robotID:3,MAGENTA");
  const EventLines back = parse_event_lines(line);
  ASSERT_EQ(back.lines.size(), 1U);
  EXPECT_EQ(back.lines[0].code, RefboxCode::GoalKick);
  EXPECT_EQ(back.lines[0].team, kTeamB);
  EXPECT_EQ(back.lines[0].robot, 3);
}

// MSLWMD's theta is 0 along the team's attacking +y; mslsim's 0 is along +x. A robot facing its
// attacking direction: team A (not turned) faces +y (pi/2), team B (turned) faces -y (-pi/2).
TEST(RefboxFrames, PoseConventionWorkedCases) {
  const RobotPose a = pose_from_msl(1.0, -8.7, 0.0, false);
  EXPECT_NEAR(a.x, 1.0, 1e-12);
  EXPECT_NEAR(a.y, -8.7, 1e-12);
  EXPECT_NEAR(a.theta, std::numbers::pi / 2, 1e-12);
  const RobotPose b = pose_from_msl(1.0, -8.7, 0.0, true);
  EXPECT_NEAR(b.x, -1.0, 1e-12);
  EXPECT_NEAR(b.y, 8.7, 1e-12);
  EXPECT_NEAR(b.theta, -std::numbers::pi / 2, 1e-12);
}

TEST(RefboxFrames, PoseConversionRoundTripsOnRandomPoses) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> pos(-11, 11), ang(-3.1, 3.1);
  for (int k = 0; k < 500; ++k) {
    const double x = pos(rng), y = pos(rng), th = ang(rng);
    const bool turned = k % 2 == 1;
    const RobotPose p = pose_from_msl(x, y, th, turned);
    const auto back = pose_to_msl(p.x, p.y, p.theta, turned);
    EXPECT_NEAR(back[0], x, 1e-9);
    EXPECT_NEAR(back[1], y, 1e-9);
    EXPECT_NEAR(std::remainder(back[2] - th, 2 * std::numbers::pi), 0.0, 1e-9);
  }
}

// A worldstate entry as teams write it: `keeper_y` is where robot 1 stands in the team's frame.
std::string entry(const std::string& team, long long ts, double keeper_y, bool quirks) {
  const std::string target = quirks ? "\"target pose\"" : "\"targetPose\"";
  const std::string ball_velocity = quirks ? "[null, null, null]" : "[0.5, 0, 0]";
  return "{\"teamName\":\"" + team + "\",\"timestamp\":" + std::to_string(ts) +
         ",\"gametimeMs\":0,\"worldstate\":{" + "\"type\":\"worldstate\",\"teamName\":\"" +
         team.substr(0, 3) + "\",\"intention\":\"x\",\"ageMs\":10,\"robots\":[" +
         "{\"id\":1,\"pose\":[0.2," + std::to_string(keeper_y) + ",0.0]," + target +
         ":[0,0,0],\"velocity\":[0,0,0]," +
         "\"intention\":\"keep\",\"batteryLevel\":90,\"ballEngaged\":0}," +
         "{\"id\":2,\"pose\":[null,null,null]," + target +
         ":[0,0,0],\"velocity\":[0,0,0],\"intention\":\"\",\"batteryLevel\":90,\"ballEngaged\":0}]"
         "," +
         "\"balls\":[{\"position\":[1.0,2.0,0.0],\"velocity\":" + ball_velocity +
         ",\"confidence\":0.9}],\"obstacles\":[]" + (quirks ? ",\"extraField\":1" : "") + "}}";
}

std::string track(const std::string& team, double keeper_y, bool quirks, int n, long long t0) {
  std::string s = "[\n";
  for (int i = 0; i < n; ++i) s += (i ? ",\n" : "") + entry(team, t0 + 100LL * i, keeper_y, quirks);
  return s + "\n]";
}

TEST(RefboxLogRead, TurnsEachTeamFromItsOwnFrameByItsKeeper) {
  // Team A writes in its own frame (keeper at -8.7); team B in the global frame (keeper at +8.7).
  const std::string path = tmp("frames.zip");
  write_zip(
      path,
      {{"m.A.msl", track("Alpha", -8.7, true, 20, 1000000)},
       {"m.B.msl", track("Bravo", 8.7, false, 10, 1000050)},
       {"m.msl",
        "1000000,00:00(00:00),Pre-Game,1,1st half\n1000500,00:00(00:00),1st Half,s,START\n"}});
  const RefboxLog log = read_refbox_zip(path);
  EXPECT_EQ(log.stem, "m");
  EXPECT_EQ(log.teams[0].name, "Alpha");
  EXPECT_EQ(log.teams[1].short_name, "Bra");
  ASSERT_EQ(log.teams[0].samples.size(), 20U);
  ASSERT_EQ(log.teams[1].samples.size(), 10U);
  // Robot 2's null pose is dropped; robot 1 (the keeper) is at its own goal in the global frame.
  ASSERT_EQ(log.teams[0].samples[0].robots.size(), 1U);
  EXPECT_NEAR(log.teams[0].samples[0].robots[0].y, -8.7, 1e-9);
  EXPECT_NEAR(log.teams[1].samples[0].robots[0].y, 8.7, 1e-9);
  EXPECT_NEAR(log.teams[1].samples[0].robots[0].x, 0.2,
              1e-9);  // B wrote the global frame: left as is
  EXPECT_NEAR(log.teams[0].samples[0].robots[0].x, 0.2, 1e-9);
  EXPECT_NEAR(log.teams[1].samples[0].t, 0.05, 1e-9);
  EXPECT_EQ(log.field_preset, "msl2016");
  // The ball as team A saw it, with null velocity read as 0.
  ASSERT_TRUE(log.teams[0].samples[0].ball.has_value());
  EXPECT_NEAR(log.teams[0].samples[0].ball->x, 1.0, 1e-9);
  EXPECT_NEAR(log.teams[0].samples[0].ball->vx, 0.0, 1e-9);
  // The repairs say what was found.
  const auto& ra = log.repairs["teams"][0];
  // Robot 1 of each entry; robot 2, dropped for its null pose, is read no further.
  EXPECT_EQ(ra["renamed_fields"]["robot.target pose -> targetPose"], 20);
  EXPECT_EQ(ra["null_values"]["ball.velocity"], 20);
  EXPECT_EQ(ra["null_values"]["robot.pose"], 20);
  EXPECT_EQ(ra["dropped"]["robot without id or pose"], 20);
  EXPECT_EQ(ra["extra_fields"]["worldstate.extraField"], 20);
  EXPECT_NEAR(ra["rate_hz"].get<double>(), 10.0, 1e-6);
  EXPECT_FALSE(log.repairs["teams"][1].contains("renamed_fields") &&
               !log.repairs["teams"][1]["renamed_fields"].empty());
}

TEST(RefboxLogRead, KeepsATruncatedArray) {
  const std::string path = tmp("truncated.zip");
  std::string a = track("Alpha", -8.7, false, 5, 1000000);
  a = a.substr(0, a.rfind('}') - 30);  // cut inside the last entry
  write_zip(path, {{"t.A.msl", a}, {"t.B.msl", track("Bravo", -8.7, false, 3, 1000000)}});
  const RefboxLog log = read_refbox_zip(path);
  EXPECT_EQ(log.teams[0].samples.size(), 4U);
  ASSERT_EQ(log.repairs["notes"].size(), 2U);  // truncated; no event lines
}

void expect_refused(const std::string& path, const std::string& needle) {
  try {
    read_refbox_zip(path);
    ADD_FAILURE() << "read " << path;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(RefboxLogRead, RefusesWhatCannotBeRead) {
  write_zip(tmp("no_b.zip"), {{"x.A.msl", "[]"}, {"x.msl", ""}});
  expect_refused(tmp("no_b.zip"), "no .B.msl entry");
  write_zip(tmp("not_json.zip"), {{"x.A.msl", "[]"}, {"x.B.msl", "this is not json"}});
  expect_refused(tmp("not_json.zip"), "entry 'x.B.msl': not JSON");
  write_zip(tmp("object.zip"), {{"x.A.msl", "{\"a\":1}"}, {"x.B.msl", "[]"}});
  expect_refused(tmp("object.zip"), "entry 'x.A.msl': not a JSON array");
  { std::ofstream(tmp("text.zip")) << "hello"; }
  expect_refused(tmp("text.zip"), "not a zip archive");
  expect_refused(tmp("missing.zip"), "no such file");
}

// The real excerpt (tests/matches/data/refbox/README.md), counted independently: 323 entries of
// Tech United at about 9 Hz (30 of them out of order), 885 of Water at about 15-18 Hz; 113 event
// lines, all in the 2016 layout, and 15 other lines; "target pose" in each of Tech United's 1,615
// robots; null obstacle positions (1,116) and velocities (3,309) from Water.
TEST(RefboxLogRead, ReadsTheRealExcerpt) {
  const RefboxLog log = read_refbox_zip(kExcerpt);
  EXPECT_EQ(log.stem, "20160703_155014");
  EXPECT_EQ(log.teams[0].name, "Tech Uni");
  EXPECT_EQ(log.teams[0].short_name, "TUE");
  EXPECT_EQ(log.teams[1].name, "Water");
  EXPECT_EQ(log.teams[0].samples.size(), 323U);
  EXPECT_EQ(log.teams[1].samples.size(), 885U);
  EXPECT_EQ(log.events.lines.size(), 113U);
  EXPECT_EQ(log.events.skipped, 15);
  EXPECT_EQ(log.events.layout_2016, 113);
  const auto& r = log.repairs["teams"];
  EXPECT_EQ(r[0]["out_of_order"], 30);
  EXPECT_EQ(r[0]["renamed_fields"]["robot.target pose -> targetPose"], 1615);
  EXPECT_EQ(r[1]["null_values"]["obstacle.position"], 1116);
  EXPECT_EQ(r[1]["null_values"]["obstacle.velocity"], 3309);
  for (std::size_t i = 1; i < log.teams[0].samples.size(); ++i)
    EXPECT_LE(log.teams[0].samples[i - 1].t, log.teams[0].samples[i].t);
  // Nobody is at a goal in the excerpt (before kick-off, along the side line): the MSL
  // convention applies, each team in its own frame, so Water is turned and both teams line up
  // at the same side line, x = +5.9 and +6.4.
  EXPECT_NEAR(log.teams[0].samples[0].robots[0].x, 5.936, 1e-9);
  EXPECT_NEAR(log.teams[1].samples[0].robots[0].x, 6.45, 1e-9);
  EXPECT_NEAR(log.teams[1].samples[0].robots[0].y, -1.66, 1e-9);
}

}  // namespace
}  // namespace mslsim::refbox
