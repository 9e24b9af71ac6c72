// A RefBox match-log zip read into one timeline (docs/refbox.md): each team's worldstates
// (`<stem>.A.msl`, `<stem>.B.msl`) turned from the team's own frame into mslsim's global frame
// (docs/design.md §2: home = team A attacks +y), and the event lines (`<stem>.msl`). Real files
// are read as they are: renamed, missing and null fields, out-of-order samples, any rate; what
// was missing or repaired is counted in `repairs`. Only what cannot be read is refused.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "matches/refbox/refbox_events.h"

namespace mslsim::refbox {

// mslsim's global frame and convention: metres, theta counter-clockwise from +x.
struct RobotPose {
  int id = 0;
  double x = 0, y = 0, theta = 0;
  double vx = 0, vy = 0, omega = 0;
  bool ball_engaged = false;
};

struct BallSeen {
  double x = 0, y = 0, z = 0;
  double vx = 0, vy = 0;
  double confidence = 0;
};

struct TeamSample {
  double t = 0;  // s since the log's epoch0_ms
  std::vector<RobotPose> robots;
  std::optional<BallSeen> ball;  // the team's most confident ball, when it saw one
};

struct TeamTrack {
  std::string name;                 // the entries' teamName ("Tech Uni")
  std::string short_name;           // the worldstate's teamName ("TUE")
  std::vector<TeamSample> samples;  // in time order
};

// A period of the log, split at the RefBox's half commands, and whether a team's own frame was
// turned by pi into the global one there (judged from where its goalkeeper stood).
struct FrameSegment {
  double from_t = 0, to_t = 0;
  std::array<bool, 2> turned{};
  std::array<std::optional<double>, 2> keeper_y;  // in the team's own frame, m
};

struct RefboxLog {
  std::string path, stem;
  std::array<TeamTrack, 2> teams;  // kTeamA (CYAN, home), kTeamB (MAGENTA, away)
  EventLines events;
  std::int64_t epoch0_ms = 0;  // t = 0: the first worldstate or event line
  std::vector<FrameSegment> frames;
  std::string
      field_preset;  // msl2016 or msl2024 (messages/field_geometry.h), from the keepers' depth
  nlohmann::json repairs;  // what was missing or repaired, per entry (docs/refbox.md)
  double t_of(std::int64_t epoch_ms) const {
    return static_cast<double>(epoch_ms - epoch0_ms) / 1000.0;
  }
};

// True when `path` is a zip archive (by its first bytes), so commands can take a log or a zip.
bool is_zip_file(const std::string& path);

// InputError (exit 2) naming the file and entry: not a zip, no .A.msl or .B.msl entry, an entry
// that is not JSON or not an array of entries.
RefboxLog read_refbox_zip(const std::string& path);

// The robots of a team turned by pi or not: a MSL worldstate pose (theta counter-clockwise from
// the team's attacking direction +y, MSLWMD) in mslsim's global frame, and back.
RobotPose pose_from_msl(double x, double y, double theta_msl, bool turned);
std::array<double, 3> pose_to_msl(double x, double y, double theta, bool turned);

}  // namespace mslsim::refbox
