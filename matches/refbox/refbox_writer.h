// A RefBox match-log zip written as RoboCup-MSL/RefBox's mslrb2015 writes it (Log.pde,
// LogMerger.pde; docs/refbox.md): `<stem>.A.msl` and `<stem>.B.msl`, JSON arrays of {teamName,
// timestamp (epoch ms), gametimeMs, worldstate} of each team, and `<stem>.msl`, the event lines
// in today's layout. A worldstate is the team's own frame and the MSL convention (metres, x
// across, y along towards the opponent goal, theta counter-clockwise from +y, MSLWMD).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "agents/agents.h"
#include "matches/refbox/refbox_events.h"

namespace mslsim::refbox {

// The wall-clock moment of simulated t = 0 in the exported timestamps: any fixed moment keeps
// the zip of one match the same from run to run (2023-11-14 22:13:20 UTC).
inline constexpr std::int64_t kDefaultExportEpochMs = 1700000000000;
// An exported obstacle's radius: an MSL robot's half width (rules: at most 52 cm square), m.
inline constexpr double kObstacleRadius = 0.26;
// The battery level written for every robot (a simulated robot's battery never runs low), %.
inline constexpr double kBatteryLevel = 100.0;

struct ExportOptions {
  double rate_hz = 10.0;  // worldstates a second per team (the RefBox asks for 10 Hz or more)
  std::int64_t epoch0_ms = kDefaultExportEpochMs;
};

// A worldstate of a team's belief: its robots, its ball (confidence 1 / (1 + sigma / m)) and the
// opponents it tracks, team frame (agents::TeamBelief) in the MSL convention.
nlohmann::json worldstate_json(const agents::TeamBelief& belief, const std::string& short_name);
// A short team name as the RefBox shows it: the first three letters, upper case.
std::string short_team_name(const std::string& name);
// A heading counter-clockwise from the team frame's +x as MSLWMD's theta (from +y).
double msl_theta(double team_theta);

class RefboxExport {
 public:
  // `names`: team A (home, CYAN) and team B (away, MAGENTA); `source`: "belief" or "truth".
  RefboxExport(std::array<std::string, 2> names, std::string source, ExportOptions options);

  // True when a worldstate sample is due at simulated time t (then call worldstate for both
  // teams and sampled()).
  bool due(double t) const { return t + 1e-9 >= next_t_; }
  void sampled() { next_t_ += 1.0 / options_.rate_hz; }
  void worldstate(int team, double t, nlohmann::json worldstate);
  // The teams' names, when known only after the first samples (they are put in at the end).
  void set_names(std::array<std::string, 2> names) { names_ = std::move(names); }
  // A RefBox command at t (mslsim's name, messages.h to_string), for `team` (kTeamA/B/kNoTeam).
  void command(double t, std::string_view mslsim_command, int team);

  // The zip's entries, and the zip itself (written to a temporary and renamed).
  std::vector<std::pair<std::string, std::string>> entries(const std::string& stem) const;
  void write(const std::string& path, const std::string& stem) const;
  std::size_t samples(int team) const { return tracks_[static_cast<std::size_t>(team)].size(); }
  std::size_t event_lines() const { return lines_.size(); }

 private:
  std::int64_t epoch(double t) const;
  double half_clock(double t) const { return half_start_ ? t - *half_start_ : 0.0; }

  std::array<std::string, 2> names_;
  std::string source_;
  ExportOptions options_;
  double next_t_ = 0.0;
  std::array<std::vector<std::string>, 2> tracks_;  // each entry's JSON text after its teamName
  std::vector<EventLine> lines_;
  std::optional<double> half_start_;
  std::string half_ = "Pre-Game";  // "1st Half", "2nd Half", ...
  bool playing_ = false;
  double run_s_ = 0.0, run_from_ = 0.0;  // the ball-in-play clock of the half
};

}  // namespace mslsim::refbox
