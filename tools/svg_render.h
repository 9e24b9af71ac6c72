// A top-down SVG picture of one moment of a match or corner log, true to the world (the view of
// tools/field_view.h: a rotation, never a mirror): the field with its lines, goals and border,
// each robot's housing with its front face, id, team colour and a label placed apart from the
// others, the ball raised by its height over its shadow, and a legend with the teams, the way
// each attacks, the score, the time and the play mode.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "matches/match/match_log.h"

namespace mslsim::tools {

struct SvgOptions {
  double pixels_per_metre = 40.0;
  bool labels = true;  // role and action labels
};

// What one picture shows: the log's header, the frame, and what only the events before it say.
struct SvgScene {
  nlohmann::json header;
  nlohmann::json frame;
  int home_goals = 0;
  int away_goals = 0;
};

// Reads `log` as far as time t: the last frame at or before t (the first when t precedes it) and
// the valid goals up to that frame. InputError when the log has no frame.
SvgScene scene_at(MatchLogReader& log, double t);

std::string render_frame_svg(const SvgScene& scene, const SvgOptions& options);

}  // namespace mslsim::tools
