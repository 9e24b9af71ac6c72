// The match log, JSON Lines schema mslsim.log/2 (docs/design.md §5, §5c; every field in
// docs/logs.md): a header line, frame lines, event lines, a summary line. Written by matches, read
// back by `mslsim render`, `replay` and tests, which read mslsim.log/1 logs as well.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "messages/field_geometry.h"
#include "matches/config/config.h"
#include "matches/match/log_file.h"

namespace mslsim {

inline constexpr std::string_view kLogSchema = "mslsim.log/2";
// /2: a touch's "push" means the push action (was: any housing moving into the ball),
// a goal's x, y are where the ball's centre crossed the line; impact, push_plan, outcome events.
inline constexpr std::string_view kOldLogSchema = "mslsim.log/1";

// The field block of the header line.
nlohmann::json field_to_json(const FieldGeometry& field);

class MatchLogWriter {
 public:
  // Opens `path` (InputError when it cannot; gzip when it ends in .gz, log_file.h) and writes the
  // header line: the schema, the binary's version, the seed, the resolved configuration, the
  // field, `teams` (docs/design.md §5b, team_file.h teams_json) when given, and the fields of
  // `extra` (a corner episode's episode, strategy and situation).
  MatchLogWriter(const std::string& path, std::uint64_t seed, const Config& config,
                 const FieldGeometry& field, const nlohmann::json& teams = nullptr,
                 const nlohmann::json& extra = nullptr);
  ~MatchLogWriter();
  MatchLogWriter(const MatchLogWriter&) = delete;
  MatchLogWriter& operator=(const MatchLogWriter&) = delete;

  // One line; `type` is added ("frame", "event", "summary").
  void frame(nlohmann::json frame);
  void event(nlohmann::json event);
  void summary(nlohmann::json summary);  // the last line; closes the log
  const std::string& path() const { return out_.path(); }

 private:
  void write_line(const nlohmann::json& line);
  LogLineWriter out_;
  bool closed_ = false;
};

struct MatchLog {
  nlohmann::json header;
  std::vector<nlohmann::json> frames;  // in time order
  std::vector<nlohmann::json> events;
  nlohmann::json summary;  // null when the log has no summary line (still running)
};

// A log read record by record, plain or gzip (a full match is too big to hold as JSON at once),
// each line checked as it is read: the one reader of logs (read_match_log, render, replay).
// Malformed or truncated lines, a missing header, a wrong schema, a file that is not a log:
// InputError naming the file and line.
class MatchLogReader {
 public:
  explicit MatchLogReader(const std::string& path);  // opens the log and reads its header line
  const nlohmann::json& header() const { return header_; }
  // The next frame, event or summary line (its "type" kept); false after the last one.
  bool next(nlohmann::json& record);
  std::string where() const { return lines_.where(); }  // "log file 'PATH' line N"
  const std::string& path() const { return lines_.path(); }

 private:
  LogLineReader lines_;
  nlohmann::json header_;
  bool has_frame_ = false;
  double last_frame_t_ = 0.0;
  bool has_summary_ = false;
};

// Reads a whole log with MatchLogReader.
MatchLog read_match_log(const std::string& path);

// The frame at simulated time t: the last frame at or before t (the first when t precedes it).
const nlohmann::json& frame_at(const MatchLog& log, double t);

}  // namespace mslsim
