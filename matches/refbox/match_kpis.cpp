#include "matches/refbox/match_kpis.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>

namespace mslsim::refbox {

using nlohmann::json;

namespace {

const char* kTeamKeys[2] = {"home", "away"};

bool starts_half(RefboxCode c) {
  return c == RefboxCode::FirstHalf || c == RefboxCode::SecondHalf ||
         c == RefboxCode::OvertimeFirstHalf || c == RefboxCode::OvertimeSecondHalf;
}
bool ends_half(RefboxCode c) {
  return c == RefboxCode::HalfTime || c == RefboxCode::EndGame || starts_half(c);
}

struct Interval {
  double from, to;
};

// The halves: from a half's command to the next half time, end of game or half; a last half
// left open ends at the last event or sample.
std::vector<Interval> halves(const std::vector<KpiEvent>& events, double last_t) {
  std::vector<Interval> out;
  double open = std::numeric_limits<double>::quiet_NaN();  // the open half's start
  for (const auto& e : events) {
    if (!std::isnan(open) && ends_half(e.code)) {
      out.push_back({open, e.t});
      open = std::numeric_limits<double>::quiet_NaN();
    }
    if (starts_half(e.code)) open = e.t;
  }
  if (!std::isnan(open)) out.push_back({open, std::max(open, last_t)});
  return out;
}

// The ball in play: from START to the next other command.
std::vector<Interval> in_play(const std::vector<KpiEvent>& events, double last_t) {
  std::vector<Interval> out;
  double open = std::numeric_limits<double>::quiet_NaN();  // the last START
  for (const auto& e : events) {
    if (!std::isnan(open) && e.code != RefboxCode::Start) {
      out.push_back({open, e.t});
      open = std::numeric_limits<double>::quiet_NaN();
    }
    if (e.code == RefboxCode::Start && std::isnan(open)) open = e.t;
  }
  if (!std::isnan(open)) out.push_back({open, std::max(open, last_t)});
  return out;
}

bool inside(const std::vector<Interval>& iv, double t) {
  return std::any_of(iv.begin(), iv.end(),
                     [t](const Interval& i) { return t >= i.from - 1e-9 && t <= i.to + 1e-9; });
}

double overlap(const std::vector<Interval>& a, const std::vector<Interval>& b) {
  double s = 0;
  for (const auto& x : a)
    for (const auto& y : b) s += std::max(0.0, std::min(x.to, y.to) - std::max(x.from, y.from));
  return s;
}

std::string_view kind_key(RefboxCode c) {
  switch (c) {
    case RefboxCode::Kickoff: return "kickoff";
    case RefboxCode::FreeKick: return "free_kick";
    case RefboxCode::GoalKick: return "goal_kick";
    case RefboxCode::ThrowIn: return "throw_in";
    case RefboxCode::Corner: return "corner";
    case RefboxCode::Penalty: return "penalty";
    case RefboxCode::DropBall: return "drop_ball";
    default: return "";
  }
}

struct RobotPath {
  double distance = 0;
  int samples = 0, jumps = 0, gaps = 0;
  std::optional<std::pair<double, std::array<double, 2>>> last;
};

// Passes and possession from the robots' ballEngaged (a RefBox log): contacts in time order.
struct EngagementKpis {
  std::array<int, 2> passes{}, completed{};
  std::array<double, 2> possession{};
};

EngagementKpis engagements(const KpiSource& s, const std::vector<KpiEvent>& events,
                           const std::vector<Interval>& play, const KpiOptions& o) {
  struct Seen {
    double t;
    int team;
    const TeamSample* sample;
  };
  std::vector<Seen> all;
  for (int team = 0; team < 2; ++team)
    for (const auto& x : s.samples[static_cast<std::size_t>(team)]) all.push_back({x.t, team, &x});
  std::stable_sort(all.begin(), all.end(), [](const Seen& a, const Seen& b) { return a.t < b.t; });
  EngagementKpis k;
  struct Contact {
    int team, id;
    std::array<double, 2> last_pos;
    double last_t;
  };
  std::optional<Contact> holder;
  std::size_t ev = 0;
  double prev_t = all.empty() ? 0.0 : all.front().t;
  for (const auto& seen : all) {
    // Possession over the time since the previous sample, to the last contact's team.
    if (holder && inside(play, prev_t) && inside(play, seen.t))
      k.possession[static_cast<std::size_t>(holder->team)] += seen.t - prev_t;
    prev_t = seen.t;
    bool command = false;
    while (ev < events.size() && events[ev].t <= seen.t) {
      command = true;
      ++ev;
    }
    if (command) holder.reset();  // a restart: possession and a pass in flight end
    for (const auto& r : seen.sample->robots) {
      if (!r.ball_engaged) continue;
      if (holder && holder->team == seen.team && holder->id == r.id) {
        holder->last_pos = {r.x, r.y};
        holder->last_t = seen.t;
        continue;
      }
      if (holder && inside(play, seen.t) &&
          std::hypot(r.x - holder->last_pos[0], r.y - holder->last_pos[1]) >= o.pass_min_distance) {
        ++k.passes[static_cast<std::size_t>(holder->team)];
        if (holder->team == seen.team) ++k.completed[static_cast<std::size_t>(holder->team)];
      }
      holder = Contact{seen.team, r.id, {r.x, r.y}, seen.t};
      break;
    }
  }
  return k;
}

json rounded(double v, double unit = 1e-3) { return std::round(v / unit) * unit; }

}  // namespace

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = std::clamp(p, 0.0, 100.0) / 100.0 * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

json world_model_error(const RefboxLog& beliefs, const KpiSource& truth) {
  // A belief and a truth frame are the same moment when nearer than half of a 20 Hz frame.
  constexpr double kSameMoment = 0.025;  // s
  json out = json::object();
  for (std::size_t team = 0; team < 2; ++team) {
    const auto& frames = truth.samples[team];
    std::vector<double> robot_err, ball_err;
    std::size_t f = 0;
    for (const auto& b : beliefs.teams[team].samples) {
      while (f + 1 < frames.size() && frames[f + 1].t <= b.t + kSameMoment) ++f;
      if (frames.empty() || std::abs(frames[f].t - b.t) > kSameMoment) continue;
      const TeamSample& tr = frames[f];
      for (const auto& r : b.robots)
        for (const auto& q : tr.robots)
          if (q.id == r.id) robot_err.push_back(std::hypot(r.x - q.x, r.y - q.y));
      if (b.ball && tr.ball)
        ball_err.push_back(std::hypot(b.ball->x - tr.ball->x, b.ball->y - tr.ball->y));
    }
    auto stats = [](const std::vector<double>& v) {
      double sum = 0;
      for (double x : v) sum += x;
      return json{
          {"mean",
           v.empty() ? 0.0 : rounded(sum / static_cast<double>(v.size()), 1e-4).get<double>()},
          {"p95", rounded(percentile(v, 95), 1e-4)},
          {"samples", v.size()}};
    };
    out[kTeamKeys[team]] = {{"robots_m", stats(robot_err)}, {"ball_m", stats(ball_err)}};
  }
  out["matched_s"] = kSameMoment;
  out["beliefs"] = beliefs.path;
  return out;
}

KpiSource kpi_source(const RefboxLog& log) {
  KpiSource s;
  s.source = log.path;
  s.kind = "refbox";
  for (std::size_t t = 0; t < 2; ++t) {
    s.names[t] = log.teams[t].name.empty() ? log.teams[t].short_name : log.teams[t].name;
    s.samples[t] = log.teams[t].samples;
  }
  for (const auto& e : log.events.lines) s.events.push_back({log.t_of(e.epoch_ms), e.code, e.team});
  std::stable_sort(s.events.begin(), s.events.end(),
                   [](const KpiEvent& a, const KpiEvent& b) { return a.t < b.t; });
  s.missing.push_back("shots, shots on target and pushes: a RefBox log holds no kicks");
  s.missing.push_back("fouls: the event lines give only cards (counted as cards)");
  s.missing.push_back("world-model error: a RefBox log holds only each team's belief, no truth");
  return s;
}

json match_kpis(const KpiSource& s, const KpiOptions& o) {
  double first = std::numeric_limits<double>::infinity(), last = -first;
  for (const auto& team : s.samples)
    if (!team.empty()) {
      first = std::min(first, team.front().t);
      last = std::max(last, team.back().t);
    }
  const double last_any = std::max(last, s.events.empty() ? last : s.events.back().t);
  const std::vector<Interval> half = halves(s.events, last_any);
  const std::vector<Interval> play = in_play(s.events, last_any);
  double halves_s = 0;
  for (const auto& h : half) halves_s += h.to - h.from;
  const double play_s = overlap(half, play);
  const double per10 = halves_s > 0 ? 600.0 / halves_s : 0.0;

  // The match: from the kick-off before the first half (the RefBox gives it before the half's
  // command) to the end of the last half; a penalty shoot-out after it is left out.
  std::vector<Interval> match;
  if (!half.empty()) {
    double from = half.front().from;
    for (const auto& e : s.events)
      if (e.t <= half.front().from && e.code == RefboxCode::Kickoff) {
        from = e.t;
        break;
      }
    match.push_back({from, half.back().to});
  }
  int starts = 0, stops = 0, outside = 0, starts_all = 0;
  std::map<std::string, int> kinds;
  std::array<std::map<std::string, int>, 2> team_kinds;
  std::array<int, 2> goals{}, cards{};
  for (const auto& e : s.events) {
    const bool in = inside(match, e.t);
    if (e.code == RefboxCode::Start) ++starts_all;
    if (e.code == RefboxCode::GoalPlus && e.team != kNoTeam)
      ++goals[static_cast<std::size_t>(e.team)];
    if (e.code == RefboxCode::GoalMinus && e.team != kNoTeam)
      --goals[static_cast<std::size_t>(e.team)];
    if ((e.code == RefboxCode::YellowCard || e.code == RefboxCode::RedCard) && e.team != kNoTeam)
      ++cards[static_cast<std::size_t>(e.team)];
    if (!in) {
      if (is_set_piece(e.code)) ++outside;
      continue;
    }
    if (e.code == RefboxCode::Start) ++starts;
    if (e.code == RefboxCode::Stop) ++stops;
    if (is_set_piece(e.code)) {
      ++kinds[std::string(kind_key(e.code))];
      if (e.team != kNoTeam)
        ++team_kinds[static_cast<std::size_t>(e.team)][std::string(kind_key(e.code))];
    }
  }
  const EngagementKpis eng = engagements(s, s.events, play, o);

  json teams = json::object();
  for (std::size_t team = 0; team < 2; ++team) {
    std::map<int, RobotPath> paths, paths_1hz;
    std::vector<double> speeds;
    std::size_t pairs = 0;
    for (const auto& sample : s.samples[team])
      for (const auto& r : sample.robots) {
        RobotPath& p = paths[r.id];
        ++p.samples;
        if (p.last) {
          const double dt = sample.t - p.last->first;
          const double d = std::hypot(r.x - p.last->second[0], r.y - p.last->second[1]);
          if (dt <= 0) continue;  // a repeated sample
          if (dt > o.max_gap)
            ++p.gaps;
          else if (d / dt > o.jump_speed)
            ++p.jumps;
          else {
            p.distance += d;
            ++pairs;
            if (d / dt >= o.moving_speed) speeds.push_back(d / dt);
          }
        }
        p.last = {sample.t, {r.x, r.y}};
        // The community's way (matchStatistics.py): the path through one sample a second.
        RobotPath& q = paths_1hz[r.id];
        if (!q.last || std::floor(sample.t) > std::floor(q.last->first)) {
          if (q.last && sample.t - q.last->first <= 1.0 + o.max_gap) {
            const double d = std::hypot(r.x - q.last->second[0], r.y - q.last->second[1]);
            if (d / (sample.t - q.last->first) <= o.jump_speed) q.distance += d;
          }
          q.last = {sample.t, {r.x, r.y}};
        }
      }
    json robots = json::array();
    double total = 0;
    for (const auto& [id, p] : paths) {
      robots.push_back({{"id", id},
                        {"distance_m", rounded(p.distance)},
                        {"distance_1hz_m", rounded(paths_1hz[id].distance)},
                        {"samples", p.samples},
                        {"jumps_left_out", p.jumps},
                        {"gaps", p.gaps}});
      total += p.distance;
    }
    json set_pieces = json::object();
    for (const char* k :
         {"kickoff", "free_kick", "goal_kick", "throw_in", "corner", "penalty", "drop_ball"})
      set_pieces[k] = team_kinds[team].contains(k) ? team_kinds[team].at(k) : 0;
    json t = {{"name", s.names[team]},
              {"goals", goals[team]},
              {"set_pieces", set_pieces},
              {"cards", cards[team]},
              {"distance_m", rounded(total)},
              {"robots", robots},
              {"speed_while_moving_m_s",
               {{"p50", rounded(percentile(speeds, 50))},
                {"p90", rounded(percentile(speeds, 90))},
                {"p99", rounded(percentile(speeds, 99))},
                {"moving_share",
                 pairs ? rounded(static_cast<double>(speeds.size()) / static_cast<double>(pairs))
                       : json(0.0)},
                {"pairs", pairs}}}};
    if (s.tournament[team].is_object()) {
      for (auto it = s.tournament[team].begin(); it != s.tournament[team].end(); ++it)
        if (it.key() != "distance_m" && it.key() != "set_pieces") t[it.key()] = it.value();
      t["passes_from"] = "kicks (docs/tournament.md)";
    } else {
      const double both = eng.possession[0] + eng.possession[1];
      t["passes"] = eng.passes[team];
      t["passes_completed"] = eng.completed[team];
      t["possession_s"] = rounded(eng.possession[team]);
      t["possession_share"] = both > 0 ? rounded(eng.possession[team] / both) : json(0.0);
      t["shots"] = nullptr;
      t["shots_on_target"] = nullptr;
      t["pushes"] = nullptr;
      t["pushes_scored"] = nullptr;
      t["passes_from"] = "ballEngaged";
    }
    teams[kTeamKeys[team]] = t;
  }
  json per_kind = json::object();
  for (const char* k :
       {"kickoff", "free_kick", "goal_kick", "throw_in", "corner", "penalty", "drop_ball"})
    per_kind[k] = {{"count", kinds.contains(k) ? kinds.at(k) : 0},
                   {"per_10_min", rounded((kinds.contains(k) ? kinds.at(k) : 0) * per10)}};
  return {{"schema", "mslsim.kpis/1"},
          {"source", s.source},
          {"kind", s.kind},
          {"definitions",
           {{"moving_speed_m_s", o.moving_speed},
            {"jump_speed_m_s", o.jump_speed},
            {"max_gap_s", o.max_gap},
            {"pass_min_distance_m", o.pass_min_distance}}},
          {"samples_span_s", std::isfinite(first) ? rounded(last - first) : json(0.0)},
          {"halves_s", rounded(halves_s)},
          {"halves", half.size()},
          {"in_play_s", rounded(play_s)},
          {"in_play_share", halves_s > 0 ? rounded(play_s / halves_s) : json(0.0)},
          {"match_s", match.empty() ? json(0.0) : rounded(match.front().to - match.front().from)},
          {"starts", starts},
          {"starts_all", starts_all},
          {"stoppages", {{"count", stops}, {"per_10_min", rounded(stops * per10)}}},
          {"set_pieces", per_kind},
          {"set_pieces_outside_match", outside},
          {"teams", teams},
          {"world_model_error", s.world_model_error},
          {"missing", s.missing}};
}

}  // namespace mslsim::refbox
