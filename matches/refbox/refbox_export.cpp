#include "matches/refbox/refbox_export.h"

#include <cstdio>
#include <ctime>
#include <numbers>

namespace mslsim::refbox {

using nlohmann::json;

std::string timed_name(std::int64_t epoch_ms) {
  const std::time_t s = static_cast<std::time_t>(epoch_ms / 1000);
  std::tm tm{};
  gmtime_r(&s, &tm);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%04d%02d%02d_%02d%02d%02d", tm.tm_year + 1900, tm.tm_mon + 1,
                tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec);
  return buf;
}

namespace {
int team_of(std::optional<Team> t) { return !t ? kNoTeam : *t == Team::Home ? kTeamA : kTeamB; }
}  // namespace

BeliefRecorder::BeliefRecorder(const std::string& home_name, const std::string& away_name,
                               ExportOptions options)
    : short_{short_team_name(home_name), short_team_name(away_name)},
      out_({home_name, away_name}, "belief", options) {}

void BeliefRecorder::see(const MatchLoop& loop) {
  const double t = loop.time();
  for (const auto& e : loop.referee_events())
    if (e.kind == referee::RefereeEventKind::Refbox)
      out_.command(t, to_string(e.command.kind), team_of(e.command.team));
  if (!out_.due(t)) return;
  for (const Team team : {Team::Home, Team::Away})
    out_.worldstate(team == Team::Home ? kTeamA : kTeamB, t,
                    worldstate_json(loop.team(team).belief(), short_[team == Team::Home ? 0 : 1]));
  out_.sampled();
}

RefboxExport export_log(MatchLogReader& log, ExportOptions options) {
  const json& h = log.header();
  std::array<std::string, 2> names{"home", "away"};
  for (std::size_t t = 0; t < 2; ++t) {
    const char* key = t == 0 ? "home" : "away";
    if (h.contains("teams") && h["teams"].contains(key))
      names[t] = h["teams"][key].value("name", key);
  }
  RefboxExport out(names, "truth", options);
  json r;
  while (log.next(r)) {
    const std::string& type = r["type"].get_ref<const std::string&>();
    if (type == "event" && r.value("kind", std::string()) == "refbox") {
      const json team = r.value("team", json(nullptr));
      out.command(r.value("t", 0.0), r.value("command", std::string()),
                  team == "home"   ? kTeamA
                  : team == "away" ? kTeamB
                                   : kNoTeam);
      continue;
    }
    if (type != "frame") continue;
    const double t = r.value("t", 0.0);
    if (!out.due(t)) continue;
    // Each team's view is the truth in its own team frame (the away frame is turned by pi).
    for (int team = 0; team < 2; ++team) {
      const double sign = team == kTeamA ? 1.0 : -1.0;
      const char* key = team == kTeamA ? "home" : "away";
      agents::TeamBelief b;
      if (r.contains("robots"))
        for (const auto& rb : r["robots"]) {
          const Vec2 pos{sign * rb.value("x", 0.0), sign * rb.value("y", 0.0)};
          const Vec2 vel{sign * rb.value("vx", 0.0), sign * rb.value("vy", 0.0)};
          if (rb.value("team", std::string()) != key) {
            b.opponents.push_back({pos, vel});
            continue;
          }
          agents::TeamBelief::Robot robot;
          robot.id = rb.value("id", 0);
          robot.pos = pos;
          robot.vel = vel;
          robot.theta = rb.value("theta", 0.0) + (team == kTeamA ? 0.0 : std::numbers::pi);
          robot.omega = rb.value("omega", 0.0);
          robot.target = pos;
          robot.target_heading = robot.theta;
          robot.has_ball = rb.value("has_ball", false);
          b.robots.push_back(robot);
        }
      if (r.contains("ball") && r["ball"].is_object()) {
        const json& ball = r["ball"];
        b.ball =
            agents::TeamBelief::Ball{{sign * ball.value("x", 0.0), sign * ball.value("y", 0.0)},
                                     {sign * ball.value("vx", 0.0), sign * ball.value("vy", 0.0)},
                                     ball.value("z", 0.0),
                                     0.0,
                                     0.0};
      }
      json ws = worldstate_json(b, short_team_name(names[static_cast<std::size_t>(team)]));
      // The robots' actions are the log's own.
      if (r.contains("robots"))
        for (auto& wr : ws["robots"])
          for (const auto& rb : r["robots"])
            if (rb.value("team", std::string()) == key && rb.value("id", 0) == wr["id"])
              wr["intention"] = rb.value("action", std::string());
      out.worldstate(team, t, std::move(ws));
    }
    out.sampled();
  }
  return out;
}

}  // namespace mslsim::refbox
