// A match or corner log (docs/design.md §5, §5c: mslsim.log/1 and /2, plain or gzip) as column
// arrays: one row per robot per frame, one per frame for the ball, one per event. The Python
// module's read_log hands them to pandas as numpy arrays without a copy per value.
//
// Times are integer milliseconds (t_ms = round(t * 1000)), so that frame times compare exactly.
// Text columns that take few values (team, role, action, play mode, event kind) are categories:
// a code per row (-1: none or empty) into a list of names in order of first appearance.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace mslsim {

struct CategoryColumn {
  std::vector<std::int16_t> codes;  // -1: none
  std::vector<std::string> names;
  void push(std::string_view name);  // "" pushes -1
};

struct RobotTable {
  std::vector<std::int64_t> t_ms;
  CategoryColumn team;
  std::vector<std::int16_t> id;
  std::vector<double> x, y, theta, vx, vy, omega;  // m, rad, m/s, rad/s (global frame)
  std::vector<std::uint8_t> has_ball;
  CategoryColumn role, action;
};

struct BallTable {
  std::vector<std::int64_t> t_ms;
  std::vector<double> x, y, z, vx, vy, vz;  // m, m/s
  CategoryColumn play_mode;
};

// Events: t_ms, kind, team and id (-1 when the event has none), and every other field of each
// kind as a column of its own (nested objects flattened with '.', e.g. scorer.team; arrays kept
// as they are), null where an event lacks it. Columns in order of first appearance.
struct EventTable {
  std::vector<std::int64_t> t_ms;
  CategoryColumn kind;
  CategoryColumn team;
  std::vector<std::int16_t> id;
  std::vector<std::string> field_names;
  std::vector<std::vector<nlohmann::json>> fields;  // fields[c][row]
};

struct LogTables {
  nlohmann::json header;
  RobotTable robots;
  BallTable ball;
  EventTable events;
  nlohmann::json summary;  // null when the log has none (still being written)
};

// Reads the log at `path`; InputError naming the file and line for anything that is not one.
LogTables read_log_tables(const std::string& path);

// t in seconds as integer milliseconds, rounded to nearest.
std::int64_t to_ms(double t);

}  // namespace mslsim
