// Log files line by line, plain or gzip (matches/match/log_file.h), and the log reader on top of
// them: a round trip both ways, files made by the system's own gzip, truncated and corrupt gzip
// data, and files that are not logs.
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "matches/match/log_file.h"
#include "matches/match/match_log.h"

namespace mslsim {
namespace {

std::string tmp(const std::string& name) {
  return std::string(MSLSIM_TEST_TMPDIR) + "/logfile_" + name;
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

// Lines of many lengths, some longer than the reader's 64 KiB chunk, with JSON-like text.
std::vector<std::string> sample_lines(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<std::string> lines;
  for (int i = 0; i < n; ++i) {
    const std::size_t length = i % 97 == 5 ? 150000 + rng() % 1000 : rng() % 300;
    std::string s = "{\"i\":" + std::to_string(i) + ",\"s\":\"";
    for (std::size_t k = 0; k < length; ++k) s += static_cast<char>('a' + rng() % 26);
    lines.push_back(s + "\"}");
  }
  lines.push_back("");  // an empty line is a line too
  lines.push_back("last");
  return lines;
}

std::vector<std::string> read_lines(const std::string& path, bool* compressed = nullptr) {
  LogLineReader r(path);
  std::vector<std::string> out;
  std::string line;
  while (r.next(line)) {
    EXPECT_EQ(r.line_number(), out.size() + 1);
    out.push_back(line);
  }
  if (compressed) *compressed = r.compressed();
  return out;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + '\n';
  return s;
}

void write_lines(const std::string& path, const std::vector<std::string>& lines) {
  LogLineWriter w(path);
  for (const auto& l : lines) w.write_line(l);
  w.close();
}

TEST(LogFile, PlainRoundTripIsTheLinesAsText) {
  const auto lines = sample_lines(400, 1);
  const std::string path = tmp("plain.log");
  write_lines(path, lines);
  EXPECT_EQ(read_bytes(path), joined(lines));  // plain text, byte for byte
  bool compressed = true;
  EXPECT_EQ(read_lines(path, &compressed), lines);
  EXPECT_FALSE(compressed);
}

TEST(LogFile, GzipRoundTripIsWhatTheSystemGzipReads) {
  const auto lines = sample_lines(400, 2);
  const std::string path = tmp("round.log.gz");
  write_lines(path, lines);
  const std::string bytes = read_bytes(path);
  ASSERT_GE(bytes.size(), 18u);
  EXPECT_EQ(static_cast<unsigned char>(bytes[0]), 0x1f);  // the gzip magic (RFC 1952)
  EXPECT_EQ(static_cast<unsigned char>(bytes[1]), 0x8b);
  // 26 equally likely letters carry log2(26) = 4.7 bits each: compressed, about 0.59 of the text.
  EXPECT_LT(static_cast<double>(bytes.size()), 0.65 * static_cast<double>(joined(lines).size()));
  // An independent decoder: the system's gzip.
  const std::string unpacked = tmp("round.unpacked");
  ASSERT_EQ(std::system(("gzip -dc " + path + " > " + unpacked).c_str()), 0);
  EXPECT_EQ(read_bytes(unpacked), joined(lines));
  bool compressed = false;
  EXPECT_EQ(read_lines(path, &compressed), lines);
  EXPECT_TRUE(compressed);
  // The same file under a plain name still reads as gzip: the reader goes by its bytes.
  const std::string renamed = tmp("renamed.log");
  write_bytes(renamed, bytes);
  EXPECT_EQ(read_lines(renamed), lines);
}

TEST(LogFile, ReadsWhatTheSystemGzipWrote) {
  const auto lines = sample_lines(50, 3);
  const std::string path = tmp("system.log");
  write_bytes(path, joined(lines) + "no newline at the end");
  ASSERT_EQ(std::system(("gzip -kf9 " + path).c_str()), 0);
  auto expected = lines;
  expected.push_back("no newline at the end");
  LogLineReader r(path + ".gz");
  std::string line;
  std::vector<std::string> got;
  while (r.next(line)) got.push_back(line);
  EXPECT_EQ(got, expected);
  EXPECT_FALSE(r.last_line_had_newline());
}

TEST(LogFile, TruncatedGzipNamesTheFileAndTheLineItBrokeIn) {
  const auto lines = sample_lines(300, 4);
  const std::string path = tmp("trunc.log.gz");
  write_lines(path, lines);
  const std::string bytes = read_bytes(path);
  for (const double keep : {0.1, 0.5, 0.99}) {
    write_bytes(
        path, bytes.substr(0, static_cast<std::size_t>(keep * static_cast<double>(bytes.size()))));
    LogLineReader r(path);
    std::string line;
    std::size_t complete = 0;
    try {
      while (r.next(line)) {
        ASSERT_LT(complete, lines.size());
        // Every line handed out before the cut is whole.
        EXPECT_EQ(line, lines[complete]);
        ++complete;
      }
      FAIL() << "no error for a gzip file cut at " << keep;
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(path), std::string::npos) << what;
      EXPECT_NE(what.find("line " + std::to_string(complete + 1) + ":"), std::string::npos) << what;
      EXPECT_NE(what.find("truncated or corrupt gzip"), std::string::npos) << what;
    }
  }
}

TEST(LogFile, CorruptGzipIsAnInputError) {
  const auto lines = sample_lines(300, 5);
  const std::string path = tmp("corrupt.log.gz");
  write_lines(path, lines);
  std::string bytes = read_bytes(path);
  for (std::size_t k = bytes.size() / 2; k < bytes.size() / 2 + 64; ++k)
    bytes[k] = static_cast<char>(~bytes[k]);
  write_bytes(path, bytes);
  ASSERT_NE(std::system(("gzip -t " + path + " 2>/dev/null").c_str()),
            0);  // gzip agrees it is broken
  EXPECT_THROW(read_lines(path), InputError);
}

TEST(LogFile, MissingFileAndUnwritablePathAreInputErrors) {
  EXPECT_THROW(LogLineReader(tmp("does_not_exist.log")), InputError);
  EXPECT_THROW(LogLineWriter("/nonexistent/dir/x.log.gz"), InputError);
  LogLineWriter w(tmp("closed.log"));
  w.close();
  w.close();  // idempotent
  EXPECT_THROW(w.write_line("x"), std::logic_error);
}

TEST(LogFile, FlushMakesEveryLineSoFarReadable) {
  const std::string path = tmp("flushed.log.gz");
  LogLineWriter w(path);
  w.write_line("one");
  w.write_line("two");
  w.flush();
  // The writer is still open (no gzip trailer yet): a reader gets both lines, then the truncation.
  LogLineReader r(path);
  std::string line;
  ASSERT_TRUE(r.next(line));
  EXPECT_EQ(line, "one");
  ASSERT_TRUE(r.next(line));
  EXPECT_EQ(line, "two");
  EXPECT_THROW(r.next(line), InputError);
}

TEST(LogFile, GzipMatchLogReadsAsThePlainOne) {
  const std::string plain = tmp("match.log"), packed = tmp("match.log.gz");
  {
    MatchLogWriter w(plain, 7, Config::defaults(), kFieldMsl2024);
    const nlohmann::json ball = {{"x", 0.0},  {"y", 0.0},  {"z", 0.0},
                                 {"vx", 0.0}, {"vy", 0.0}, {"vz", 0.0}};
    const nlohmann::json none = nlohmann::json::array();
    w.frame({{"t", 0.0}, {"play_mode", "stopped"}, {"ball", ball}, {"robots", none}});
    w.event({{"t", 0.01},
             {"kind", "refbox"},
             {"command", "START"},
             {"team", nullptr},
             {"ball", ball},
             {"robots", none}});
    w.frame({{"t", 0.05}, {"play_mode", "play"}, {"ball", ball}, {"robots", none}});
    w.summary({{"score", {{"home", 0}, {"away", 2}}}});
  }
  write_lines(packed, read_lines(plain));
  const MatchLog a = read_match_log(plain), b = read_match_log(packed);
  EXPECT_EQ(a.header, b.header);
  EXPECT_EQ(a.frames, b.frames);
  EXPECT_EQ(a.events, b.events);
  EXPECT_EQ(b.summary["score"]["away"], 2);
}

TEST(LogFile, AFileThatIsNoLogSaysSo) {
  auto message = [](const std::string& path) {
    try {
      MatchLogReader r(path);
      return std::string("no error");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
  };
  // A pretty-printed result, as --json writes it: named for what it is.
  const std::string result = tmp("result.json");
  write_bytes(result,
              nlohmann::json{{"schema", "mslsim.corners/1"}, {"episodes", 3}}.dump(2) + "\n");
  std::string what = message(result);
  EXPECT_NE(what.find(result + "' line 1: not a match log"), std::string::npos) << what;
  EXPECT_NE(what.find("mslsim.corners/1 result"), std::string::npos) << what;
  // The same result on one line, gzip.
  const std::string packed = tmp("result.json.gz");
  write_lines(packed, {nlohmann::json{{"schema", "mslsim.sweep/1"}}.dump()});
  what = message(packed);
  EXPECT_NE(what.find("mslsim.sweep/1 result"), std::string::npos) << what;
  // Text and binary noise.
  const std::string text = tmp("notes.txt");
  write_bytes(text, "hello\nworld\n");
  what = message(text);
  EXPECT_NE(what.find(text + "' line 1: not a match log"), std::string::npos) << what;
  write_bytes(text, std::string("\x7f"
                                "ELF\x02\x01\x01\0\0\0",
                                10));
  EXPECT_NE(message(text).find("not a match log"), std::string::npos);
  write_bytes(text, "");
  EXPECT_NE(message(text).find("empty"), std::string::npos);
}

// Whole files (results, read as logs are): what the system's gzip wrote and plain text alike, a
// gzip writer for a name without .gz, nothing for a missing file, an error for corrupt data.
TEST(LogFile, WholeFilesReadPlainOrGzip) {
  const auto lines = sample_lines(20, 9);
  const std::string plain = tmp("whole.json");
  write_bytes(plain, joined(lines));
  ASSERT_EQ(std::system(("gzip -kf " + plain).c_str()), 0);
  EXPECT_EQ(read_whole_file(plain), joined(lines));
  EXPECT_EQ(read_whole_file(plain + ".gz"), joined(lines));
  const std::string packed = tmp("whole.tmp");  // gzip though the name says nothing of it
  {
    LogLineWriter w(packed, true);
    for (const auto& l : lines) w.write_line(l);
    w.close();
  }
  EXPECT_EQ(read_bytes(packed).substr(0, 2), "\x1f\x8b");
  EXPECT_EQ(read_whole_file(packed), joined(lines));
  EXPECT_FALSE(read_whole_file(tmp("no_such_file.json")));
  const std::string bytes = read_bytes(plain + ".gz");
  write_bytes(tmp("cut.json.gz"), bytes.substr(0, bytes.size() / 2));
  EXPECT_THROW(read_whole_file(tmp("cut.json.gz")), InputError);
}

}  // namespace
}  // namespace mslsim
