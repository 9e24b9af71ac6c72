// The KPIs of one match from its robots over time and its RefBox commands, the same for a RefBox
// match log and an mslsim log (docs/refbox.md, `mslsim kpis`): distance driven per robot, the
// robot speed while moving, stoppages and set pieces per 10 minutes, the share of time in play,
// passes and possession, and the tournament's KPIs (docs/tournament.md) where the log holds them.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "matches/refbox/refbox_log.h"

namespace mslsim::refbox {

struct KpiOptions {
  double moving_speed =
      0.2;  // m/s: a robot slower than this between two samples stands (above pose noise)
  double jump_speed = 7.0;  // m/s: faster than any MSL robot drives: a relocalisation, not driven
  double max_gap = 1.0;     // s: samples farther apart are not joined into a path
  double pass_min_distance =
      1.0;  // m: a change of ball holder nearer than this is a duel, not a pass
};

struct KpiEvent {
  double t = 0;
  RefboxCode code = RefboxCode::Other;
  int team = kNoTeam;
};

// What the KPIs are computed from.
struct KpiSource {
  std::string source, kind;                        // the file; "refbox" or "mslsim"
  std::array<std::string, 2> names;                // the log's own team names (team A / home first)
  std::array<std::vector<TeamSample>, 2> samples;  // each team's robots over time, global frame
  std::vector<KpiEvent> events;                    // the RefBox commands, in time order
  // Per team {shots, passes, ...} as docs/tournament.md defines them (an mslsim log), or null:
  // then passes and possession come from the robots' ballEngaged.
  std::array<nlohmann::json, 2> tournament{nullptr, nullptr};
  nlohmann::json world_model_error = nullptr;        // per team, when the log holds the beliefs
  nlohmann::json missing = nlohmann::json::array();  // what the log cannot give, in words
};

KpiSource kpi_source(const RefboxLog& log);

// Each team's world-model error: its beliefs (a RefBox zip that mslsim wrote during the match,
// `match --refbox-log`) against the truth of the same match's log (`source`, kind mslsim), at
// the moments both hold: {home, away} of {"robots_m", "ball_m"} each {"mean", "p95", "samples"}
// (the distance of a believed position from the true one), "matched_s" the tolerance.
nlohmann::json world_model_error(const RefboxLog& beliefs, const KpiSource& truth);

// The result, schema mslsim.kpis/1 (docs/refbox.md).
nlohmann::json match_kpis(const KpiSource& source, const KpiOptions& options);

// The p-th percentile (0..100) by linear interpolation between order statistics (numpy's
// default); 0 for no values.
double percentile(std::vector<double> values, double p);

}  // namespace mslsim::refbox
