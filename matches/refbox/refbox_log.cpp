#include "matches/refbox/refbox_log.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <set>
#include <string_view>

#include "matches/config/config.h"
#include "matches/config/guarded_json.h"
#include "matches/refbox/zip_archive.h"

namespace mslsim::refbox {
namespace {

using nlohmann::json;

// A keeper standing farther than this from the centre line marks its team's own goal side;
// nearer, the segment's frame is left as the team wrote it (docs/refbox.md).
constexpr double kKeeperSideMinY = 3.0;  // m: well inside a half of the 18-22 m field
// Keepers no deeper than this stand on the 18 m field of 2016 (goal line at 9 m), else the
// 22 m one of today (goal line at 11 m).
constexpr double kField2016MaxKeeperY = 9.6;  // m

// The fields the RefBox's worldstate schema (MSLWMD) names, by level.
const std::set<std::string, std::less<>> kEntryFields{"teamName", "timestamp", "gametimeMs",
                                                      "worldstate"};
const std::set<std::string, std::less<>> kWorldFields{"type",  "teamName",  "intention", "robots",
                                                      "balls", "obstacles", "ageMs"};
const std::set<std::string, std::less<>> kRobotFields{
    "id", "pose", "targetPose", "velocity", "intention", "batteryLevel", "ballEngaged"};
const std::set<std::string, std::less<>> kBallFields{"position", "velocity", "confidence"};
const std::set<std::string, std::less<>> kObstacleFields{"position", "velocity", "radius",
                                                         "confidence"};

// Names real teams write for a schema field.
const std::map<std::string, std::string, std::less<>> kAliases{{"target pose", "targetPose"},
                                                               {"targetpose", "targetPose"}};

// What one entry (.A.msl or .B.msl) held that the schema does not say, counted by kind and path.
struct Tally {
  std::map<std::string, int> missing, nulls, renamed, extra, dropped;
  int entries = 0, out_of_order = 0;
  json to_json() const {
    auto m = [](const std::map<std::string, int>& x) {
      json o = json::object();
      for (const auto& [k, v] : x) o[k] = v;
      return o;
    };
    return {{"entries", entries},          {"missing_fields", m(missing)},
            {"null_values", m(nulls)},     {"renamed_fields", m(renamed)},
            {"extra_fields", m(extra)},    {"dropped", m(dropped)},
            {"out_of_order", out_of_order}};
  }
};

// A field of `obj` by its schema name (or a name real teams write for it).
const json* field(const json& obj, std::string_view name, const std::string& where, Tally& tally) {
  if (auto it = obj.find(name); it != obj.end()) return &*it;
  for (const auto& [alias, canonical] : kAliases)
    if (canonical == name)
      if (auto it = obj.find(alias); it != obj.end()) {
        ++tally.renamed[where + "." + alias + " -> " + canonical];
        return &*it;
      }
  ++tally.missing[where + "." + std::string(name)];
  return nullptr;
}

void note_extra(const json& obj, const std::set<std::string, std::less<>>& known,
                const std::string& where, Tally& tally) {
  for (auto it = obj.begin(); it != obj.end(); ++it)
    if (!known.contains(it.key()) && !kAliases.contains(it.key()))
      ++tally.extra[where + "." + it.key()];
}

std::optional<double> number(const json* v, const std::string& path, Tally& tally) {
  if (!v) return std::nullopt;
  if (v->is_number()) return v->get<double>();
  if (v->is_boolean()) return v->get<bool>() ? 1.0 : 0.0;
  ++tally.nulls[path];
  return std::nullopt;
}

// [x, y, z] (or [x, y]); nullopt and counted when missing, short or holding a null.
std::optional<std::array<double, 3>> vec3(const json* v, const std::string& path, Tally& tally) {
  if (!v) return std::nullopt;
  if (!v->is_array() || v->size() < 2) {
    ++tally.nulls[path];
    return std::nullopt;
  }
  std::array<double, 3> out{};
  for (std::size_t i = 0; i < 3 && i < v->size(); ++i) {
    if (!(*v)[i].is_number()) {
      ++tally.nulls[path];
      return std::nullopt;
    }
    out[i] = (*v)[i].get<double>();
  }
  return out;
}

// A sample in the team's own frame (MSL convention), before it is turned.
struct RawRobot {
  int id;
  std::array<double, 3> pose, velocity;
  bool ball_engaged;
};
struct RawSample {
  std::int64_t epoch_ms;
  std::vector<RawRobot> robots;
  std::optional<std::array<double, 3>> ball, ball_velocity;
  double ball_confidence = 0;
};
struct RawTrack {
  std::string name, short_name;
  std::vector<RawSample> samples;
  Tally tally;
};

void read_entry(const json& e, RawTrack& track) {
  Tally& tally = track.tally;
  ++tally.entries;
  if (!e.is_object()) {
    ++tally.dropped["entry not an object"];
    return;
  }
  note_extra(e, kEntryFields, "entry", tally);
  const auto ts = number(field(e, "timestamp", "entry", tally), "entry.timestamp", tally);
  if (!ts) {
    ++tally.dropped["entry without timestamp"];
    return;
  }
  if (const json* n = field(e, "teamName", "entry", tally);
      n && n->is_string() && track.name.empty())
    track.name = n->get<std::string>();
  const json* ws = field(e, "worldstate", "entry", tally);
  if (!ws || !ws->is_object()) {
    ++tally.dropped["entry without worldstate"];
    return;
  }
  note_extra(*ws, kWorldFields, "worldstate", tally);
  if (const json* n = field(*ws, "teamName", "worldstate", tally);
      n && n->is_string() && track.short_name.empty())
    track.short_name = n->get<std::string>();
  field(*ws, "type", "worldstate", tally);
  field(*ws, "intention", "worldstate", tally);
  field(*ws, "ageMs", "worldstate", tally);
  RawSample s;
  s.epoch_ms = static_cast<std::int64_t>(std::llround(*ts));
  if (const json* robots = field(*ws, "robots", "worldstate", tally); robots && robots->is_array())
    for (const auto& r : *robots) {
      if (!r.is_object()) continue;
      note_extra(r, kRobotFields, "robot", tally);
      const auto id = number(field(r, "id", "robot", tally), "robot.id", tally);
      const auto pose = vec3(field(r, "pose", "robot", tally), "robot.pose", tally);
      if (!id || !pose) {
        ++tally.dropped["robot without id or pose"];
        continue;
      }
      field(r, "targetPose", "robot", tally);
      field(r, "intention", "robot", tally);
      field(r, "batteryLevel", "robot", tally);
      const auto vel = vec3(field(r, "velocity", "robot", tally), "robot.velocity", tally);
      const auto engaged =
          number(field(r, "ballEngaged", "robot", tally), "robot.ballEngaged", tally);
      s.robots.push_back({static_cast<int>(*id), *pose, vel.value_or(std::array<double, 3>{}),
                          engaged.value_or(0.0) > 0.5});
    }
  if (const json* balls = field(*ws, "balls", "worldstate", tally); balls && balls->is_array()) {
    double best = -std::numeric_limits<double>::infinity();
    for (const auto& b : *balls) {
      if (!b.is_object()) continue;
      note_extra(b, kBallFields, "ball", tally);
      const auto pos = vec3(field(b, "position", "ball", tally), "ball.position", tally);
      const auto vel = vec3(field(b, "velocity", "ball", tally), "ball.velocity", tally);
      const double conf =
          number(field(b, "confidence", "ball", tally), "ball.confidence", tally).value_or(0.0);
      if (pos && conf > best) {
        best = conf;
        s.ball = pos;
        s.ball_velocity = vel;
        s.ball_confidence = conf;
      }
    }
  }
  if (const json* obstacles = field(*ws, "obstacles", "worldstate", tally);
      obstacles && obstacles->is_array())
    for (const auto& o : *obstacles) {
      if (!o.is_object()) continue;
      note_extra(o, kObstacleFields, "obstacle", tally);
      for (const char* k : {"position", "velocity"})
        vec3(field(o, k, "obstacle", tally), std::string("obstacle.") + k, tally);
      for (const char* k : {"radius", "confidence"})
        number(field(o, k, "obstacle", tally), std::string("obstacle.") + k, tally);
    }
  if (!track.samples.empty() && s.epoch_ms < track.samples.back().epoch_ms) ++tally.out_of_order;
  track.samples.push_back(std::move(s));
}

// Reads a team's JSON array entry by entry (a whole match is 100 MB or more of JSON: each entry
// is dropped once read) with the guarded reader (matches/config/guarded_json.h: no nesting past
// its limit, no duplicate key, no number past a double; extra fields and nulls are JSON and read as
// ever). A truncated array (the RefBox stopped mid-write) keeps what was read.
RawTrack read_track(const std::string& path, const ZipEntry& z, json& notes) {
  RawTrack track;
  const std::string source = "zip file '" + path + "' entry '" + z.name + "'";
  JsonArrayRead read;
  try {
    read = read_guarded_json_array(z.data, source,
                                   [&](json&& entry, std::size_t) { read_entry(entry, track); });
  } catch (const InputError& e) {
    const std::string what = e.what();
    if (what.find("not a JSON array") != std::string::npos)
      throw InputError(source + ": not a JSON array of worldstate entries");
    if (const auto m = what.find("malformed JSON"); m != std::string::npos)
      throw InputError(source + ": not JSON (" + what.substr(m) + ")");
    throw;  // too deep, a duplicate key, a number past a double: named as the reader says
  }
  if (read.truncated)
    notes.push_back(z.name + ": truncated after entry " + std::to_string(track.tally.entries) +
                    "; the entries before it are kept");
  std::stable_sort(track.samples.begin(), track.samples.end(),
                   [](const RawSample& a, const RawSample& b) { return a.epoch_ms < b.epoch_ms; });
  return track;
}

bool ends_with(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

// The goalkeeper's own-frame y in a segment: of the robots with enough samples there, the one
// whose median position lies farthest along the field from the centre line.
std::optional<double> keeper_y(const RawTrack& track, std::int64_t from_ms, std::int64_t to_ms) {
  std::map<int, std::vector<double>> ys, xs;
  for (const auto& s : track.samples) {
    if (s.epoch_ms < from_ms || s.epoch_ms >= to_ms) continue;
    for (const auto& r : s.robots) {
      ys[r.id].push_back(r.pose[1]);
      xs[r.id].push_back(r.pose[0]);
    }
  }
  std::optional<double> best;
  for (auto& [id, y] : ys) {
    const double my = median(y);
    if (std::abs(median(xs[id])) > kKeeperSideMinY) continue;  // not in front of a goal
    if (!best || std::abs(my) > std::abs(*best)) best = my;
  }
  if (best && std::abs(*best) < kKeeperSideMinY) return std::nullopt;
  return best;
}

double wrap(double a) { return std::atan2(std::sin(a), std::cos(a)); }

}  // namespace

RobotPose pose_from_msl(double x, double y, double theta_msl, bool turned) {
  // MSLWMD: theta 0 faces the team's attacking direction (+y), counter-clockwise positive;
  // mslsim's theta is counter-clockwise from +x (docs/design.md §2).
  const double s = turned ? -1.0 : 1.0;
  RobotPose p;
  p.x = s * x;
  p.y = s * y;
  p.theta = wrap(theta_msl + std::numbers::pi / 2 + (turned ? std::numbers::pi : 0.0));
  return p;
}

std::array<double, 3> pose_to_msl(double x, double y, double theta, bool turned) {
  const double s = turned ? -1.0 : 1.0;
  return {s * x, s * y, wrap(theta - std::numbers::pi / 2 - (turned ? std::numbers::pi : 0.0))};
}

bool is_zip_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[4] = {};
  return in.read(magic, 4) && magic[0] == 'P' && magic[1] == 'K' && magic[2] == 3 && magic[3] == 4;
}

RefboxLog read_refbox_zip(const std::string& path) {
  const std::vector<ZipEntry> entries = read_zip(path);
  const ZipEntry *a = nullptr, *b = nullptr, *ev = nullptr;
  for (const auto& e : entries) {
    if (ends_with(e.name, ".A.msl"))
      a = a ? a : &e;
    else if (ends_with(e.name, ".B.msl"))
      b = b ? b : &e;
    else if (ends_with(e.name, ".merged.msl"))
      continue;
    else if (ends_with(e.name, ".msl"))
      ev = ev ? ev : &e;
  }
  if (!a || !b)
    throw InputError("zip file '" + path + "': no " + std::string(!a ? ".A.msl" : ".B.msl") +
                     " entry (a RefBox match log holds <stem>.A.msl, <stem>.B.msl and <stem>.msl)");
  RefboxLog log;
  log.path = path;
  log.stem = a->name.substr(0, a->name.size() - 6);
  if (const auto slash = log.stem.rfind('/'); slash != std::string::npos)
    log.stem = log.stem.substr(slash + 1);
  json notes = json::array();
  std::array<RawTrack, 2> raw{read_track(path, *a, notes), read_track(path, *b, notes)};
  if (ev)
    log.events = parse_event_lines(ev->data, {raw[0].name, raw[0].short_name},
                                   {raw[1].name, raw[1].short_name});
  else
    notes.push_back("no <stem>.msl entry: no event lines");

  std::int64_t epoch0 = std::numeric_limits<std::int64_t>::max();
  for (const auto& t : raw)
    if (!t.samples.empty()) epoch0 = std::min(epoch0, t.samples.front().epoch_ms);
  if (!log.events.lines.empty()) epoch0 = std::min(epoch0, log.events.lines.front().epoch_ms);
  log.epoch0_ms = epoch0 == std::numeric_limits<std::int64_t>::max() ? 0 : epoch0;

  // Segments between the half commands; a team's frame is judged in each.
  std::vector<std::int64_t> cuts{std::numeric_limits<std::int64_t>::min()};
  for (const auto& e : log.events.lines)
    if (e.code == RefboxCode::FirstHalf || e.code == RefboxCode::SecondHalf ||
        e.code == RefboxCode::OvertimeFirstHalf || e.code == RefboxCode::OvertimeSecondHalf)
      cuts.push_back(e.epoch_ms);
  cuts.push_back(std::numeric_limits<std::int64_t>::max());
  std::array<std::optional<bool>, 2> last_turn;
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    FrameSegment seg;
    seg.from_t = k == 0 ? -std::numeric_limits<double>::infinity() : log.t_of(cuts[k]);
    seg.to_t =
        k + 2 == cuts.size() ? std::numeric_limits<double>::infinity() : log.t_of(cuts[k + 1]);
    for (int team = 0; team < 2; ++team) {
      seg.keeper_y[static_cast<std::size_t>(team)] =
          keeper_y(raw[static_cast<std::size_t>(team)], cuts[k], cuts[k + 1]);
      const auto& ky = seg.keeper_y[static_cast<std::size_t>(team)];
      // Team A (home) defends -y in the global frame, team B +y.
      if (ky) last_turn[static_cast<std::size_t>(team)] = team == kTeamA ? *ky > 0 : *ky < 0;
    }
    log.frames.push_back(seg);
  }
  // A segment without a keeper to judge by takes the nearest judged one; with none at all, the
  // MSL convention: each team reports in its own frame, attacking +y (team B is turned).
  for (int team = 0; team < 2; ++team) {
    const auto t = static_cast<std::size_t>(team);
    std::optional<bool> carry;
    for (auto& seg : log.frames)
      if (seg.keeper_y[t]) carry = team == kTeamA ? *seg.keeper_y[t] > 0 : *seg.keeper_y[t] < 0;
    for (auto it = log.frames.rbegin(); it != log.frames.rend(); ++it) {
      if (it->keeper_y[t]) carry = team == kTeamA ? *it->keeper_y[t] > 0 : *it->keeper_y[t] < 0;
      it->turned[t] = carry.value_or(team == kTeamB);
    }
  }

  double deepest = 0.0;
  for (const auto& f : log.frames)
    for (const auto& k : f.keeper_y)
      if (k) deepest = std::max(deepest, std::abs(*k));
  log.field_preset = deepest > 0.0 && deepest <= kField2016MaxKeeperY ? "msl2016" : "msl2024";
  json repairs = {{"notes", notes}, {"field_preset", log.field_preset}, {"teams", json::array()}};
  for (int team = 0; team < 2; ++team) {
    const auto ti = static_cast<std::size_t>(team);
    RawTrack& r = raw[ti];
    TeamTrack& out = log.teams[ti];
    out.name = r.name;
    out.short_name = r.short_name;
    std::size_t seg = 0;
    for (const auto& s : r.samples) {
      TeamSample ts;
      ts.t = log.t_of(s.epoch_ms);
      while (seg + 1 < log.frames.size() && ts.t >= log.frames[seg].to_t) ++seg;
      const bool turned = log.frames[seg].turned[ti];
      const double sign = turned ? -1.0 : 1.0;
      for (const auto& rr : s.robots) {
        RobotPose p = pose_from_msl(rr.pose[0], rr.pose[1], rr.pose[2], turned);
        p.id = rr.id;
        p.vx = sign * rr.velocity[0];
        p.vy = sign * rr.velocity[1];
        p.omega = rr.velocity[2];
        p.ball_engaged = rr.ball_engaged;
        ts.robots.push_back(p);
      }
      if (s.ball) {
        BallSeen seen{sign * (*s.ball)[0], sign * (*s.ball)[1], (*s.ball)[2], 0, 0,
                      s.ball_confidence};
        if (s.ball_velocity) {
          seen.vx = sign * (*s.ball_velocity)[0];
          seen.vy = sign * (*s.ball_velocity)[1];
        }
        ts.ball = seen;
      }
      out.samples.push_back(std::move(ts));
    }
    // The sampling rate: the median interval between samples.
    std::vector<double> gaps;
    for (std::size_t i = 1; i < out.samples.size(); ++i)
      gaps.push_back(out.samples[i].t - out.samples[i - 1].t);
    const double gap = median(gaps);
    json segs = json::array();
    for (const auto& f : log.frames)
      segs.push_back(
          {{"from_t", std::isfinite(f.from_t) ? json(f.from_t) : json(nullptr)},
           {"to_t", std::isfinite(f.to_t) ? json(f.to_t) : json(nullptr)},
           {"keeper_y_own_frame", f.keeper_y[ti] ? json(*f.keeper_y[ti]) : json(nullptr)},
           {"turned", f.turned[ti]}});
    json t = r.tally.to_json();
    t["entry"] = team == kTeamA ? a->name : b->name;
    t["team"] = out.name;
    t["short_name"] = out.short_name;
    t["samples"] = out.samples.size();
    t["rate_hz"] = gap > 0 ? 1.0 / gap : 0.0;
    t["frames"] = segs;
    repairs["teams"].push_back(t);
  }
  repairs["events"] = {{"lines", log.events.lines.size()},
                       {"skipped_lines", log.events.skipped},
                       {"layout_2016", log.events.layout_2016},
                       {"layout_today", log.events.layout_today},
                       {"unknown_descriptions", log.events.unknown_descriptions}};
  log.repairs = std::move(repairs);
  return log;
}

}  // namespace mslsim::refbox
