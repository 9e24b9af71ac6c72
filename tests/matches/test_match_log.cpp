// The mslsim.log/2 writer and reader: a round trip, the reader's errors on bad logs, /1 logs read.
#include <fstream>

#include <gtest/gtest.h>

#include "matches/match/match_log.h"

namespace mslsim {
namespace {

std::string tmp(const std::string& name) { return std::string(MSLSIM_TEST_TMPDIR) + "/" + name; }

// A frame with every field a frame must have (docs/schemas/log_frame.json): no robots.
nlohmann::json frame(double t, const char* play_mode) {
  return {{"type", "frame"},
          {"t", t},
          {"play_mode", play_mode},
          {"ball", {{"x", 0.0}, {"y", 0.0}, {"z", 0.0}, {"vx", 0.0}, {"vy", 0.0}, {"vz", 0.0}}},
          {"robots", nlohmann::json::array()}};
}

std::string read_all(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(MatchLog, RoundTripKeepsHeaderFramesEventsSummary) {
  const std::string path = tmp("round.log");
  {
    MatchLogWriter w(path, 42, Config::defaults(), kFieldMsl2016);
    w.frame(frame(0.0, "stopped"));
    w.event({{"t", 0.01},
             {"kind", "refbox"},
             {"command", "START"},
             {"team", nullptr},
             {"ball", frame(0.0, "play")["ball"]},
             {"robots", nlohmann::json::array()}});
    w.frame(frame(0.05, "play"));
    w.summary({{"score", {{"home", 1}, {"away", 0}}}});
  }
  const MatchLog log = read_match_log(path);
  EXPECT_EQ(log.header["schema"], "mslsim.log/2");
  EXPECT_EQ(log.header["seed"], 42);
  EXPECT_DOUBLE_EQ(log.header["field"]["length"].get<double>(), 18.0);
  EXPECT_DOUBLE_EQ(log.header["field"]["penalty_mark"].get<double>(), 3.0);
  EXPECT_EQ(log.header["config"], Config::defaults().to_json());
  ASSERT_EQ(log.frames.size(), 2u);
  ASSERT_EQ(log.events.size(), 1u);
  EXPECT_EQ(log.events[0]["type"], "event");
  EXPECT_EQ(log.summary["score"]["home"], 1);
  EXPECT_DOUBLE_EQ(frame_at(log, 0.04)["t"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(frame_at(log, 0.05)["t"].get<double>(), 0.05);
  EXPECT_DOUBLE_EQ(frame_at(log, 99.0)["t"].get<double>(), 0.05);
  // Every line is one JSON object with a type.
  const std::string text = read_all(path);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 5);
}

TEST(MatchLog, TruncatedLineIsAnInputErrorWithItsLine) {
  const std::string path = tmp("trunc.log");
  {
    MatchLogWriter w(path, 1, Config::defaults(), kFieldMsl2024);
    w.frame(frame(0.0, "stopped"));
  }
  std::string text = read_all(path);
  std::ofstream(path, std::ios::trunc) << text << "{\"type\":\"frame\",\"t\":0.0";
  try {
    read_match_log(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
  }
}

TEST(MatchLog, ReaderRejectsBadStructure) {
  const std::string p = tmp("bad.log");
  auto expect_error = [&](const std::string& text, const std::string& needle) {
    std::ofstream(p, std::ios::trunc) << text;
    try {
      read_match_log(p);
      ADD_FAILURE() << "no error for: " << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expect_error("", "empty");
  expect_error("{\"type\":\"frame\",\"t\":0}\n", "first line must be the header");
  expect_error("{\"type\":\"header\",\"schema\":\"other/2\"}\n",
               "is not mslsim.log/2 (or mslsim.log/1)");
  const std::string header =
      R"({"type":"header","schema":"mslsim.log/1","seed":1,"config":{},"field":{}})"
      "\n";
  const auto line = [](double t) { return frame(t, "play").dump() + "\n"; };
  expect_error(header + line(1) + line(0.5), "backwards");
  expect_error(header + "{\"type\":\"frame\"}\n", "without a numeric");
  expect_error(header + "{\"type\":\"blob\"}\n", "unknown line type");
  expect_error(header + "{\"type\":\"summary\"}\n{\"type\":\"frame\",\"t\":1}\n",
               "after the summary");
  expect_error(header + "[1]\n", "expected an object");
  // Every line meets its schema (docs/schemas/log_*.json), the error naming the field.
  expect_error(R"({"type":"header","schema":{},"seed":1,"config":{},"field":{}})"
               "\n",
               "schema {} is not mslsim.log/2");
  expect_error(R"({"type":"header","schema":"mslsim.log/2","config":{},"field":{}})"
               "\n",
               "the header: (top level): missing required key \"seed\"");
  expect_error(R"({"type":"header","schema":"mslsim.log/2","seed":1,"config":{},)"
               R"("field":{"preset":4},"teams":{"home":{"name":[]}}})"
               "\n",
               "the header: field.preset: expected string, got integer 4");
  expect_error(R"({"type":"header","schema":"mslsim.log/2","seed":1,"config":{},)"
               R"("field":{},"teams":{"home":{"name":[]}}})"
               "\n",
               "the header: teams.home.name: expected string, got array []");
  nlohmann::json f = frame(1, "play");
  f["ball"].erase("vx");
  expect_error(header + f.dump() + "\n", "line 2: a frame: ball: missing required key \"vx\"");
  f = frame(1, "play");
  f["robots"] = {{{"team", "home"}, {"id", 1}, {"x", 0}, {"y", 0}, {"theta", "north"}}};
  expect_error(header + f.dump() + "\n", "a frame: robots[0].theta: expected number, got string");
  f["robots"][0]["theta"] = 0;
  f["robots"][0]["id"] = 6;
  expect_error(header + f.dump() + "\n", "a frame: robots[0].id: must be <= 5, got 6");
  expect_error(header + R"({"type":"event","t":1,"kind":"role","team":"home","id":1,"from":""})"
                        "\n",
               "an event: (top level): missing required key \"to\"");
  expect_error(header + R"({"type":"event","t":1,"kind":"impact","team":"home","id":1,"face":0,)"
                        R"("how":"push","x":0,"y":0,"v_in":[1],"v_out":[0,0],"v_surface":[0,0],)"
                        R"("normal":[0,1],"v_in_n":0,"v_in_t":0,"v_out_n":0,"v_out_t":0})"
                        "\n",
               "an event: v_in: expected at least 2 items, got 1");
  expect_error(header + R"({"type":"event","t":1,"kind":"refbox","command":7,"team":null,)"
                        R"("ball":{"x":0,"y":0,"z":0,"vx":0,"vy":0,"vz":0},"robots":[]})"
                        "\n",
               "an event: command: expected string, got integer 7");
}

TEST(MatchLog, LogsOfTheFormerSchemaStillRead) {
  const std::string p = tmp("old_schema.log");
  std::ofstream(p, std::ios::trunc)
      << R"({"type":"header","schema":"mslsim.log/1","seed":3,"config":{},"field":{}})"
         "\n"
      << frame(0.5, "play").dump()
      << "\n"
      // An event of a kind this reader does not know passes with the common fields.
      << R"({"type":"event","t":0.6,"kind":"whistle","team":null})"
         "\n"
      << R"({"type":"summary"})"
         "\n";
  const MatchLog log = read_match_log(p);
  EXPECT_EQ(log.header["seed"], 3);
  EXPECT_EQ(log.frames.size(), 1u);
  EXPECT_EQ(log.events.size(), 1u);
}

TEST(MatchLog, UnwritablePathIsAnInputError) {
  EXPECT_THROW(MatchLogWriter("/nonexistent/dir/x.log", 1, Config::defaults(), kFieldMsl2024),
               InputError);
}

}  // namespace
}  // namespace mslsim
