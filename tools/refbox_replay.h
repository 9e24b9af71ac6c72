// A RefBox match log (matches/refbox/refbox_log.h) as replay data (mslsim.replay/1, the same
// page as an mslsim log, docs/viewing.md): frames at a fixed rate, each team's robots from its
// latest worldstate, the ball as each team saw it (ball_views, the main ball team A's when it
// saw one, else team B's) and the event lines as refbox events on the time line.
#pragma once

#include <nlohmann/json.hpp>

#include "matches/refbox/refbox_log.h"
#include "tools/replay_data.h"

namespace mslsim::tools {

// A team's worldstate older than this is not drawn (the team stopped sending): s.
inline constexpr double kRefboxHoldS = 1.0;
// Frames a second of the replay when --rate leaves it open: Hz (above the 8-20 Hz teams send).
inline constexpr double kRefboxReplayRateHz = 20.0;

// The records an mslsim log would hold (header, frames, events, summary) for a RefBox log.
struct RefboxRecords {
  nlohmann::json header;
  std::vector<nlohmann::json> records;  // frames and events in time order, then the summary
};
RefboxRecords refbox_records(const refbox::RefboxLog& log, double rate_hz);

nlohmann::json refbox_replay_data(const refbox::RefboxLog& log, const ReplayOptions& options);

}  // namespace mslsim::tools
