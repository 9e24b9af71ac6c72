// The data a replay page plays (format mslsim.replay/1, docs/viewing.md): a match or corner log
// read once, its frames packed as columns of whole numbers at a fixed precision, each column
// stored as differences from the frame before (a full match of 36,000 frames is a few MB), and
// its events and decisions kept as they are, rounded.
#pragma once

#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "matches/match/match_log.h"

namespace mslsim::tools {

struct ReplayOptions {
  double max_rate_hz = 0.0;  // keep at most this many frames a second; 0 keeps every frame
};

// Fixed precisions of the packed columns.
inline constexpr double kReplayTimeUnit = 0.001;      // s: times in milliseconds
inline constexpr double kReplayPositionUnit = 0.005;  // m: positions in 5 mm steps
inline constexpr double kReplayAngleUnit = 0.001;     // rad: headings in milliradians

// Reads the whole log (InputError naming the file and line, as MatchLogReader does).
nlohmann::json replay_data(MatchLogReader& log, const ReplayOptions& options);

// The same from any source of records: a header and then frame, event and summary records
// (`next` fills one and returns false after the last). A frame may carry "ball_views":
// [{"team", "x", "y"}] (x absent: not seen), the ball as each team saw it, packed as
// frames.ball_views [{"team", "x", "y", "present"}].
nlohmann::json replay_data(const nlohmann::json& header,
                           const std::function<bool(nlohmann::json&)>& next,
                           const std::string& source, const ReplayOptions& options);

}  // namespace mslsim::tools
