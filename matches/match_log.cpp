#include "matches/match_log.h"

#include <algorithm>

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
                               const FieldGeometry& field, const json& teams)
    : path_(path), out_(path, std::ios::binary | std::ios::trunc) {
  if (!out_) throw InputError("log file '" + path + "': cannot be written");
  json header = {{"type", "header"},
                 {"schema", kLogSchema},
                 {"seed", seed},
                 {"config", config.to_json()},
                 {"field", field_to_json(field)}};
  if (!teams.is_null()) header["teams"] = teams;
  write_line(header);
}

MatchLogWriter::~MatchLogWriter() { out_.flush(); }

void MatchLogWriter::write_line(const json& line) {
  if (closed_) throw std::logic_error("log '" + path_ + "' written after its summary");
  out_ << line.dump() << '\n';
  if (!out_) throw std::runtime_error("log '" + path_ + "': write failed");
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
  out_.flush();
  closed_ = true;
}

MatchLog read_match_log(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("log file '" + path + "': cannot be read");
  MatchLog log;
  std::string line;
  std::size_t number = 0;
  bool ended_with_newline = true;
  while (std::getline(in, line)) {
    ++number;
    ended_with_newline = !in.eof();
    if (line.empty()) continue;
    const std::string where = "log file '" + path + "' line " + std::to_string(number);
    json record;
    try {
      record = json::parse(line);
    } catch (const json::parse_error& e) {
      throw InputError(where + ": malformed or truncated JSON line (" + std::string(e.what()) + ")");
    }
    if (!record.is_object() || !record.contains("type") || !record["type"].is_string())
      throw InputError(where + ": expected an object with a \"type\"");
    const std::string type = record["type"];
    if (number == 1) {
      if (type != "header") throw InputError(where + ": the first line must be the header");
      if (record.value("schema", "") != kLogSchema)
        throw InputError(where + ": schema '" + record.value("schema", std::string("?")) +
                         "' is not " + std::string(kLogSchema));
      log.header = std::move(record);
      continue;
    }
    if (!log.summary.is_null()) throw InputError(where + ": a line after the summary");
    if (type == "frame") {
      if (!record.contains("t") || !record["t"].is_number())
        throw InputError(where + ": a frame without a numeric \"t\"");
      if (!log.frames.empty() && record["t"].get<double>() < log.frames.back()["t"].get<double>())
        throw InputError(where + ": frame time goes backwards");
      log.frames.push_back(std::move(record));
    } else if (type == "event") {
      log.events.push_back(std::move(record));
    } else if (type == "summary") {
      log.summary = std::move(record);
    } else {
      throw InputError(where + ": unknown line type '" + type + "'");
    }
  }
  if (number == 0) throw InputError("log file '" + path + "': empty");
  if (!ended_with_newline && log.summary.is_null())
    throw InputError("log file '" + path + "' line " + std::to_string(number) +
                     ": truncated (no newline at the end and no summary)");
  return log;
}

const json& frame_at(const MatchLog& log, double t) {
  if (log.frames.empty()) throw InputError("log has no frames");
  auto it = std::upper_bound(log.frames.begin(), log.frames.end(), t,
                             [](double v, const json& f) { return v < f["t"].get<double>(); });
  return it == log.frames.begin() ? log.frames.front() : *std::prev(it);
}

}  // namespace mslsim
