#include "tools/refbox_replay.h"

#include <algorithm>
#include <cmath>

#include "matches/match/match_log.h"
#include "messages/field_geometry.h"

namespace mslsim::tools {

using nlohmann::json;
using refbox::RefboxCode;

namespace {

const char* team_key(int team) { return team == refbox::kTeamA ? "home" : "away"; }

// The play mode (docs/design.md §5) after a RefBox code; nullopt: unchanged.
std::optional<std::string> mode_after(RefboxCode c, const std::string& now) {
  if (c == RefboxCode::Start) return std::string("play");
  if (c == RefboxCode::Stop) return std::string("stopped");
  if (refbox::is_set_piece(c)) return std::string("set_piece");
  if (c == RefboxCode::HalfTime) return std::string("half_time");
  if (c == RefboxCode::EndGame) return std::string("ended");
  if (c == RefboxCode::FirstHalf || c == RefboxCode::SecondHalf ||
      c == RefboxCode::OvertimeFirstHalf || c == RefboxCode::OvertimeSecondHalf)
    return std::string("stopped");
  (void)now;
  return std::nullopt;
}

json event_json(const refbox::RefboxLog& log, const refbox::EventLine& e) {
  json out = {{"type", "event"},
              {"kind", "refbox"},
              {"t", log.t_of(e.epoch_ms)},
              {"command", std::string(refbox::command_name_of(e.code))},
              {"team", e.team == refbox::kNoTeam ? json(nullptr) : json(team_key(e.team))},
              {"description", e.description},
              {"game_state", e.game_state},
              {"gametime", e.gametime}};
  if (e.robot) out["robot"] = *e.robot;
  return out;
}

}  // namespace

RefboxRecords refbox_records(const refbox::RefboxLog& log, double rate_hz) {
  RefboxRecords out;
  const FieldGeometry field = field_preset(log.field_preset).value_or(kFieldMsl2024);
  json teams = json::object();
  for (int t = 0; t < 2; ++t) {
    const auto& track = log.teams[static_cast<std::size_t>(t)];
    teams[team_key(t)] = {{"name", track.name.empty() ? track.short_name : track.name},
                          {"short_name", track.short_name},
                          {"origin", "refbox log"}};
  }
  out.header = {{"type", "header"}, {"schema", "refbox.match_log"}, {"source", log.path},
                {"stem", log.stem}, {"epoch0_ms", log.epoch0_ms},   {"field", field_to_json(field)},
                {"teams", teams},   {"repairs", log.repairs}};

  double begin = std::numeric_limits<double>::infinity(), end = -begin;
  for (const auto& track : log.teams)
    if (!track.samples.empty()) {
      begin = std::min(begin, track.samples.front().t);
      end = std::max(end, track.samples.back().t);
    }
  std::vector<json> frames;
  if (std::isfinite(begin)) {
    std::array<std::size_t, 2> next{};
    std::size_t ev = 0;
    std::string mode = "stopped";
    json ball = {{"x", 0.0}, {"y", 0.0}, {"z", 0.0}};
    const double step = 1.0 / rate_hz;
    const auto count = static_cast<long long>(std::floor((end - begin) / step + 1e-9)) + 1;
    for (long long k = 0; k < count; ++k) {
      const double t = begin + static_cast<double>(k) * step;
      while (ev < log.events.lines.size() && log.t_of(log.events.lines[ev].epoch_ms) <= t + 1e-9) {
        if (auto m = mode_after(log.events.lines[ev].code, mode)) mode = *m;
        ++ev;
      }
      json robots = json::array(), views = json::array();
      std::optional<json> main_ball;
      for (int team = 0; team < 2; ++team) {
        const auto& samples = log.teams[static_cast<std::size_t>(team)].samples;
        auto& i = next[static_cast<std::size_t>(team)];
        while (i < samples.size() && samples[i].t <= t + 1e-9) ++i;
        const refbox::TeamSample* s =
            i > 0 && t - samples[i - 1].t <= kRefboxHoldS ? &samples[i - 1] : nullptr;
        json view = {{"team", team_key(team)}};
        if (s) {
          for (const auto& r : s->robots)
            robots.push_back({{"team", team_key(team)},
                              {"id", r.id},
                              {"x", r.x},
                              {"y", r.y},
                              {"theta", r.theta},
                              {"vx", r.vx},
                              {"vy", r.vy},
                              {"omega", r.omega},
                              {"role", ""},
                              {"action", ""},
                              {"has_ball", r.ball_engaged}});
          if (s->ball) {
            view["x"] = s->ball->x;
            view["y"] = s->ball->y;
            if (!main_ball)
              main_ball = json{{"x", s->ball->x}, {"y", s->ball->y}, {"z", s->ball->z}};
          }
        }
        views.push_back(view);
      }
      if (main_ball) ball = *main_ball;
      frames.push_back({{"type", "frame"},
                        {"t", t},
                        {"play_mode", mode},
                        {"ball", ball},
                        {"robots", robots},
                        {"ball_views", views}});
    }
  }
  // Frames and events merged in time order (an event before the frame of the same time).
  std::size_t f = 0;
  for (const auto& e : log.events.lines) {
    const double te = log.t_of(e.epoch_ms);
    while (f < frames.size() && frames[f]["t"].get<double>() < te - 1e-9)
      out.records.push_back(std::move(frames[f++]));
    out.records.push_back(event_json(log, e));
    if (e.code == RefboxCode::GoalPlus && e.team != refbox::kNoTeam)
      out.records.push_back({{"type", "event"},
                             {"kind", "goal"},
                             {"t", te},
                             {"team", team_key(e.team)},
                             {"valid", true}});
  }
  while (f < frames.size()) out.records.push_back(std::move(frames[f++]));
  out.records.push_back({{"type", "summary"}, {"repairs", log.repairs}});
  return out;
}

json refbox_replay_data(const refbox::RefboxLog& log, const ReplayOptions& options) {
  const double rate = options.max_rate_hz > 0 ? options.max_rate_hz : kRefboxReplayRateHz;
  RefboxRecords rec = refbox_records(log, rate);
  std::size_t i = 0;
  return replay_data(
      rec.header,
      [&](json& record) {
        if (i >= rec.records.size()) return false;
        record = std::move(rec.records[i++]);
        return true;
      },
      log.path, ReplayOptions{});
}

}  // namespace mslsim::tools
