// The mslsim.log/2 writer and reader: a round trip, the reader's errors on bad logs, /1 logs read.
#include <fstream>

#include <gtest/gtest.h>

#include "matches/match/match_log.h"

namespace mslsim {
namespace {

std::string tmp(const std::string& name) { return std::string(MSLSIM_TEST_TMPDIR) + "/" + name; }

std::string read_all(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(MatchLog, RoundTripKeepsHeaderFramesEventsSummary) {
  const std::string path = tmp("round.log");
  {
    MatchLogWriter w(path, 42, Config::defaults(), kFieldMsl2016);
    w.frame({{"t", 0.0}, {"play_mode", "stopped"}});
    w.event({{"t", 0.01}, {"kind", "refbox"}, {"command", "START"}});
    w.frame({{"t", 0.05}, {"play_mode", "play"}});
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
    w.frame({{"t", 0.0}});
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
  const std::string header = "{\"type\":\"header\",\"schema\":\"mslsim.log/1\"}\n";
  expect_error(header + "{\"type\":\"frame\",\"t\":1}\n{\"type\":\"frame\",\"t\":0.5}\n",
               "backwards");
  expect_error(header + "{\"type\":\"frame\"}\n", "without a numeric");
  expect_error(header + "{\"type\":\"blob\"}\n", "unknown line type");
  expect_error(header + "{\"type\":\"summary\"}\n{\"type\":\"frame\",\"t\":1}\n",
               "after the summary");
  expect_error(header + "[1]\n", "expected an object");
}

TEST(MatchLog, LogsOfTheFormerSchemaStillRead) {
  const std::string p = tmp("old_schema.log");
  std::ofstream(p, std::ios::trunc)
      << "{\"type\":\"header\",\"schema\":\"mslsim.log/1\",\"seed\":3}\n"
      << "{\"type\":\"frame\",\"t\":0.5}\n{\"type\":\"summary\"}\n";
  const MatchLog log = read_match_log(p);
  EXPECT_EQ(log.header["seed"], 3);
  EXPECT_EQ(log.frames.size(), 1u);
}

TEST(MatchLog, UnwritablePathIsAnInputError) {
  EXPECT_THROW(MatchLogWriter("/nonexistent/dir/x.log", 1, Config::defaults(), kFieldMsl2024),
               InputError);
}

}  // namespace
}  // namespace mslsim
