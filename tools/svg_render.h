// A top-down SVG picture of one frame of a match log: the field with its lines, goals and
// safety border, robots with heading, team colour, id and role, the ball with its height.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "matches/match_log.h"

namespace mslsim::tools {

struct SvgOptions {
  double pixels_per_metre = 40.0;
  bool labels = true;  // robot ids, roles and actions
};

std::string render_frame_svg(const MatchLog& log, const nlohmann::json& frame, const SvgOptions& options);

}  // namespace mslsim::tools
