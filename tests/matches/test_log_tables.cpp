// A log as column arrays (matches/match/log_tables.h): a hand-written log of two frames, three
// events and a summary, plain and gzip, gives the rows written, integer milliseconds rounded from
// the frames' times, categories in order of first appearance and event fields as columns.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "matches/config/config.h"
#include "matches/match/log_file.h"
#include "matches/match/log_tables.h"

using namespace mslsim;

namespace {

std::string tmp(const std::string& name) {
  return std::string(MSLSIM_TEST_TMPDIR) + "/logtables_" + name;
}

const char* const kLines[] = {
    R"({"type":"header","schema":"mslsim.log/2","seed":3,"config":{},"field":{}})",
    R"({"type":"frame","t":735.0500000000001,"play_mode":"play","ball":{"x":1,"y":2,"z":0,"vx":0.5,"vy":0,"vz":0},)"
    R"("robots":[{"team":"home","id":1,"x":-5,"y":0,"theta":0.1,"vx":0,"vy":0,"omega":0,"has_ball":false,"role":"goalkeeper","action":"keeper_cover"},)"
    R"({"team":"away","id":2,"x":3,"y":1,"theta":3,"vx":1,"vy":0,"omega":0.5,"has_ball":true,"role":"","action":""}]})",
    R"({"type":"event","t":735.06,"kind":"touch","team":"away","id":2,"how":"capture","x":1.1,"y":2})",
    R"({"type":"frame","t":735.1,"play_mode":"stopped","ball":{"x":1.2,"y":2,"z":0,"vx":0,"vy":0,"vz":0},)"
    R"("robots":[{"team":"away","id":2,"x":3.1,"y":1,"theta":3,"vx":1,"vy":0,"omega":0.5,"has_ball":true,"role":"attacker_main","action":"dribble"}]})",
    R"({"type":"event","t":735.1004,"kind":"goal","team":"away","scorer":{"team":"away","id":2},"own_goal":false,)"
    R"("valid":true,"x":0.1,"y":9,"z":0,"t_cross":735.1})",
    R"({"type":"event","t":736,"kind":"refbox","command":"STOP","team":null,)"
    R"("ball":{"x":1.2,"y":2,"z":0,"vx":0,"vy":0,"vz":0},"robots":[]})",
    R"({"type":"summary","score":{"home":0,"away":1}})",
};

void write_log(const std::string& path) {
  LogLineWriter out(path);
  for (const char* line : kLines) out.write_line(line);
  out.close();
}

}  // namespace

TEST(LogTables, ColumnsHoldTheRowsOfAHandWrittenLogPlainOrGzip) {
  for (const std::string name : {"plain.log", "packed.log.gz"}) {
    const std::string path = tmp(name);
    write_log(path);
    const LogTables t = read_log_tables(path);
    EXPECT_EQ(t.header["seed"], 3);
    EXPECT_EQ(t.summary["score"]["away"], 1);
    // Robots: one row per robot per frame, 2 + 1.
    ASSERT_EQ(t.robots.t_ms.size(), 3u);
    EXPECT_EQ(t.robots.t_ms[0], 735050);  // 735.0500000000001 s
    EXPECT_EQ(t.robots.t_ms[2], 735100);
    EXPECT_EQ(t.robots.team.names, (std::vector<std::string>{"home", "away"}));
    EXPECT_EQ(t.robots.team.codes, (std::vector<std::int16_t>{0, 1, 1}));
    EXPECT_EQ(t.robots.id, (std::vector<std::int16_t>{1, 2, 2}));
    EXPECT_DOUBLE_EQ(t.robots.x[2], 3.1);
    EXPECT_DOUBLE_EQ(t.robots.omega[1], 0.5);
    EXPECT_EQ(t.robots.has_ball, (std::vector<std::uint8_t>{0, 1, 1}));
    EXPECT_EQ(t.robots.role.codes, (std::vector<std::int16_t>{0, -1, 1}));  // "" is none
    EXPECT_EQ(t.robots.role.names, (std::vector<std::string>{"goalkeeper", "attacker_main"}));
    EXPECT_EQ(t.robots.action.names[1], "dribble");
    // Ball: one row per frame.
    ASSERT_EQ(t.ball.t_ms.size(), 2u);
    EXPECT_DOUBLE_EQ(t.ball.x[1], 1.2);
    EXPECT_DOUBLE_EQ(t.ball.vx[0], 0.5);
    EXPECT_EQ(t.ball.play_mode.names, (std::vector<std::string>{"play", "stopped"}));
    // Events: fixed columns, then each field once, null where an event has none.
    ASSERT_EQ(t.events.t_ms.size(), 3u);
    EXPECT_EQ(t.events.t_ms, (std::vector<std::int64_t>{735060, 735100, 736000}));
    EXPECT_EQ(t.events.kind.names, (std::vector<std::string>{"touch", "goal", "refbox"}));
    EXPECT_EQ(t.events.team.codes, (std::vector<std::int16_t>{0, 0, -1}));
    EXPECT_EQ(t.events.id, (std::vector<std::int16_t>{2, -1, -1}));
    // (each event's fields in key order, as nlohmann::json keeps them)
    const std::vector<std::string> fields{
        "how",     "x",      "y",      "own_goal", "scorer.id", "scorer.team",
        "t_cross", "valid",  "z",      "ball.vx",  "ball.vy",   "ball.vz",
        "ball.x",  "ball.y", "ball.z", "command",  "robots"};
    ASSERT_EQ(t.events.field_names, fields);
    for (const auto& column : t.events.fields) EXPECT_EQ(column.size(), 3u);
    EXPECT_EQ(t.events.fields[0][0], "capture");
    EXPECT_TRUE(t.events.fields[0][1].is_null());
    EXPECT_EQ(t.events.fields[1][1], 0.1);   // the goal's x, in the touch's column
    EXPECT_EQ(t.events.fields[4][1], 2);     // scorer.id
    EXPECT_EQ(t.events.fields[12][2], 1.2);  // the refbox event's ball.x
    EXPECT_EQ(t.events.fields[15][2], "STOP");
    EXPECT_TRUE(t.events.fields[15][0].is_null());
  }
}

TEST(LogTables, WhatIsNotALogIsRefusedNamingTheFileAndLine) {
  const std::string path = tmp("broken.log");
  {
    std::ofstream out(path);
    out << kLines[0] << "\n"
        << R"({"type":"frame","t":1,"robots":[]})"
        << "\n";
  }
  try {
    read_log_tables(path);
    FAIL() << "a frame without a ball was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_log_tables(tmp("missing.log")), InputError);
}
