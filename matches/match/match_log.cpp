#include "matches/match/match_log.h"

#include <algorithm>

#include "matches/config/guarded_json.h"
#include "matches/config/json_schema.h"
#include "matches/version.h"

namespace mslsim {

using nlohmann::json;

json field_to_json(const FieldGeometry& f) {
  return {{"preset", std::string(f.preset)},
          {"length", f.length},
          {"width", f.width},
          {"border", f.border},
          {"goal_width", f.goal_width},
          {"goal_depth", f.goal_depth},
          {"goal_height", f.goal_height},
          {"penalty_area_depth", f.penalty_area_depth},
          {"penalty_area_width", f.penalty_area_width},
          {"goal_area_depth", f.goal_area_depth},
          {"goal_area_width", f.goal_area_width},
          {"penalty_mark", f.penalty_mark},
          {"centre_circle_radius", f.centre_circle_radius},
          {"corner_arc_radius", f.corner_arc_radius},
          {"line_width", f.line_width}};
}

MatchLogWriter::MatchLogWriter(const std::string& path, std::uint64_t seed, const Config& config,
                               const FieldGeometry& field, const json& teams, const json& extra)
    : out_(path) {
  json header = {
      {"type", "header"}, {"schema", kLogSchema},       {"version", std::string(mslsim_version())},
      {"seed", seed},     {"config", config.to_json()}, {"field", field_to_json(field)}};
  if (!teams.is_null()) header["teams"] = teams;
  if (extra.is_object()) header.update(extra);
  write_line(header);
}

MatchLogWriter::~MatchLogWriter() =
    default;  // LogLineWriter closes (a log without summary: still running)

void MatchLogWriter::write_line(const json& line) {
  if (closed_) throw std::logic_error("log '" + path() + "' written after its summary");
  out_.write_line(line.dump());
}

void MatchLogWriter::frame(json frame) {
  frame["type"] = "frame";
  write_line(frame);
}

void MatchLogWriter::event(json event) {
  event["type"] = "event";
  write_line(event);
}

void MatchLogWriter::summary(json summary) {
  summary["type"] = "summary";
  write_line(summary);
  out_.close();
  closed_ = true;
}

namespace {

// Line 1 of a file that is no log: say what the file is when it is a result (a pretty-printed
// result's first line is a lone '{'), so that the user knows which command reads it.
[[noreturn]] void not_a_log(const std::string& path, const std::string& why) {
  std::string schema;
  try {
    LogLineReader whole(path);
    std::string text, line;
    while (whole.next(line)) text += line + '\n';
    const json j = read_guarded_json(text, "log file '" + path + "'");
    if (j.is_object() && j.contains("schema") && j["schema"].is_string()) schema = j["schema"];
  } catch (const std::exception&) {  // not JSON as a whole either: the line's own reason is all
  }
  std::string message =
      "log file '" + path + "' line 1: not a match log (" + std::string(kLogSchema) + "): ";
  if (!schema.empty())
    message += "it is a " + schema + " result (mslsim report draws results)";
  else
    message += why;
  throw InputError(message);
}

}  // namespace

namespace {

// A frame or an event against its schema (docs/schemas/log_frame.json, log_event.json): the
// fields that render, replay, kpis and export read without asking, with their types. An event of
// a kind the schema lists (definitions/kind_NAME) meets that kind's fields too; another kind is
// read with the common fields only, so that a newer writer's events pass through.
void check_shape(const json& record, const std::string& type, const std::string& where) {
  if (type == "summary") return;  // free-form: read by nothing but the replay's page
  const JsonSchema& schema = embedded_json_schema(type == "frame" ? "log_frame" : "log_event");
  auto bad = schema.violation(record);
  if (!bad && type == "event") {
    const std::string kind = "kind_" + record["kind"].get<std::string>();
    if (schema.has_definition(kind)) bad = schema.violation(record, kind);
  }
  if (bad) throw InputError(where + ": " + (type == "frame" ? "a frame: " : "an event: ") + *bad);
}

}  // namespace

MatchLogReader::MatchLogReader(const std::string& path) : lines_(path) {
  std::string line;
  if (!lines_.next(line)) throw InputError("log file '" + path + "': empty");
  json record;
  try {
    record = read_guarded_json(line, "log file '" + path + "' line 1");
  } catch (const InputError& e) {
    if (!is_guarded_json(line, {.max_depth = std::size_t(-1)}))
      not_a_log(path, "the first line is not a JSON header line");
    throw;  // JSON, but too deep, with a duplicate key or a number past a double
  }
  if (!record.is_object() || !record.contains("type") || !record["type"].is_string()) {
    if (record.is_object() && record.contains("schema")) not_a_log(path, "no header line");
    throw InputError(where() + ": expected an object with a \"type\"");
  }
  if (record["type"] != "header") throw InputError(where() + ": the first line must be the header");
  const json& schema = record.contains("schema") ? record["schema"] : json("?");
  if (schema != kLogSchema && schema != kOldLogSchema)
    throw InputError(where() + ": schema " + schema.dump() + " is not " + std::string(kLogSchema) +
                     " (or " + std::string(kOldLogSchema) + ")");
  if (!lines_.last_line_had_newline())
    throw InputError(where() + ": truncated (the header has no newline)");
  for (const char* section : {"config", "field", "teams"})
    if (record.contains(section) && !record[section].is_object())
      throw InputError(where() + ": the header's \"" + section + "\" is not an object");
  // The fields every reader of a log relies on, with their types (docs/schemas/log_header.json).
  if (const auto bad = embedded_json_schema("log_header").violation(record))
    throw InputError(where() + ": the header: " + *bad);
  header_ = std::move(record);
}

bool MatchLogReader::next(json& record) {
  std::string line;
  do {
    if (!lines_.next(line)) return false;
  } while (line.empty());
  const std::string where = lines_.where();
  record = read_guarded_json(line, where);
  if (!record.is_object() || !record.contains("type") || !record["type"].is_string())
    throw InputError(where + ": expected an object with a \"type\"");
  if (has_summary_) throw InputError(where + ": a line after the summary");
  const std::string& type = record["type"].get_ref<const std::string&>();
  if (type == "frame") {
    if (!record.contains("t") || !record["t"].is_number())
      throw InputError(where + ": a frame without a numeric \"t\"");
    const double t = record["t"].get<double>();
    if (has_frame_ && t < last_frame_t_) throw InputError(where + ": frame time goes backwards");
    has_frame_ = true;
    last_frame_t_ = t;
  } else if (type == "summary") {
    has_summary_ = true;
  } else if (type != "event") {
    throw InputError(where + ": unknown line type '" + type + "'");
  }
  check_shape(record, type, where);
  if (!lines_.last_line_had_newline() && !has_summary_)
    throw InputError(where + ": truncated (no newline at the end and no summary)");
  return true;
}

MatchLog read_match_log(const std::string& path) {
  MatchLogReader reader(path);
  MatchLog log;
  log.header = reader.header();
  json record;
  while (reader.next(record)) {
    const std::string type = record["type"];
    if (type == "frame")
      log.frames.push_back(std::move(record));
    else if (type == "event")
      log.events.push_back(std::move(record));
    else
      log.summary = std::move(record);
  }
  return log;
}

const json& frame_at(const MatchLog& log, double t) {
  if (log.frames.empty()) throw InputError("log has no frames");
  auto it = std::upper_bound(log.frames.begin(), log.frames.end(), t,
                             [](double v, const json& f) { return v < f["t"].get<double>(); });
  return it == log.frames.begin() ? log.frames.front() : *std::prev(it);
}

}  // namespace mslsim
