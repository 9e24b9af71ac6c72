#include "matches/refbox/refbox_writer.h"

#include <cctype>
#include <cmath>
#include <numbers>

#include "matches/refbox/zip_archive.h"

namespace mslsim::refbox {

using nlohmann::json;

double msl_theta(double team_theta) {
  // MSLWMD: 0 along the team's attacking direction (+y), counter-clockwise positive.
  const double a = team_theta - std::numbers::pi / 2;
  return std::atan2(std::sin(a), std::cos(a));
}

std::string short_team_name(const std::string& name) {
  std::string out;
  for (char c : name)
    if (std::isalnum(static_cast<unsigned char>(c)) && out.size() < 3)
      out += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out.empty() ? "MSL" : out;
}

namespace {
// Millimetres and milliradians, as the RefBox's own examples write them (a full match stays
// tens of MB, not hundreds).
double r3(double v) { return std::round(v * 1000.0) / 1000.0; }
}  // namespace

json worldstate_json(const agents::TeamBelief& b, const std::string& short_name) {
  json robots = json::array(), balls = json::array(), obstacles = json::array();
  for (const auto& r : b.robots)
    robots.push_back(
        {{"id", r.id},
         {"pose", {r3(r.pos.x), r3(r.pos.y), r3(msl_theta(r.theta))}},
         {"targetPose", {r3(r.target.x), r3(r.target.y), r3(msl_theta(r.target_heading))}},
         {"velocity", {r3(r.vel.x), r3(r.vel.y), r3(r.omega)}},
         {"intention", std::string(agents::to_string(r.action))},
         {"batteryLevel", kBatteryLevel},
         {"ballEngaged", r.has_ball ? 1 : 0}});
  if (b.ball)
    balls.push_back({{"position", {r3(b.ball->pos.x), r3(b.ball->pos.y), r3(b.ball->z)}},
                     {"velocity", {r3(b.ball->vel.x), r3(b.ball->vel.y), 0.0}},
                     {"confidence", r3(1.0 / (1.0 + b.ball->sigma))}});
  for (const auto& o : b.opponents)
    obstacles.push_back({{"position", {r3(o.pos.x), r3(o.pos.y)}},
                         {"velocity", {r3(o.vel.x), r3(o.vel.y)}},
                         {"radius", kObstacleRadius},
                         {"confidence", 1.0}});
  const double age = b.ball ? b.ball->age : 0.0;
  return {{"type", "worldstate"},
          {"teamName", short_name},
          {"intention", ""},
          {"robots", robots},
          {"balls", balls},
          {"obstacles", obstacles},
          {"ageMs", std::llround(age * 1000.0)}};
}

RefboxExport::RefboxExport(std::array<std::string, 2> names, std::string source,
                           ExportOptions options)
    : names_(std::move(names)), source_(std::move(source)), options_(options) {}

std::int64_t RefboxExport::epoch(double t) const {
  return options_.epoch0_ms + std::llround(t * 1000.0);
}

void RefboxExport::worldstate(int team, double t, json ws) {
  json entry = {{"timestamp", epoch(t)},
                {"gametimeMs", std::llround(half_clock(t) * 1000.0)},
                {"worldstate", std::move(ws)},
                {"mslsim", {{"worldstate", source_}}}};
  std::string text = entry.dump();
  tracks_[static_cast<std::size_t>(team)].push_back(
      text.substr(1));  // "{" is put back with the name
}

void RefboxExport::command(double t, std::string_view mslsim_command, int team) {
  const RefboxCode code = code_of_command(mslsim_command);
  if (code == RefboxCode::FirstHalf || code == RefboxCode::SecondHalf) {
    half_start_ = t;
    half_ = code == RefboxCode::FirstHalf ? "1st Half" : "2nd Half";
    run_s_ = 0.0;
  }
  if (playing_ && code != RefboxCode::Start) {
    run_s_ += t - run_from_;
    playing_ = false;
  }
  if (code == RefboxCode::Start && !playing_) {
    playing_ = true;
    run_from_ = t;
  }
  std::string state = half_;
  if (code == RefboxCode::HalfTime)
    state = half_ = "Halftime";
  else if (code == RefboxCode::EndGame)
    state = half_ = "End Game";
  else if (code != RefboxCode::Start && code != RefboxCode::FirstHalf &&
           code != RefboxCode::SecondHalf && (half_ == "1st Half" || half_ == "2nd Half"))
    state = half_ + " - STOP";
  EventLine e;
  e.epoch_ms = epoch(t);
  e.gametime =
      clock_text(half_clock(t)) + "(" + clock_text(run_s_ + (playing_ ? t - run_from_ : 0.0)) + ")";
  e.game_state = state;
  e.code = code;
  e.description = std::string(description_of(code));
  if (e.description.empty()) e.description = std::string(mslsim_command);
  e.team = team;
  lines_.push_back(std::move(e));
}

std::vector<std::pair<std::string, std::string>> RefboxExport::entries(
    const std::string& stem) const {
  std::vector<std::pair<std::string, std::string>> out;
  std::string events;
  for (const auto& e : lines_) events += format_event_line(e) + "\n";
  out.emplace_back(stem + ".msl", events);
  for (std::size_t team = 0; team < 2; ++team) {
    std::string a = "[\n";
    const std::string head = "{\"teamName\":" + json(names_[team]).dump() + ",";
    for (std::size_t i = 0; i < tracks_[team].size(); ++i)
      a += (i ? ",\n" : "") + head + tracks_[team][i];
    a += "\n]\n";
    out.emplace_back(stem + (team == 0 ? ".A.msl" : ".B.msl"), std::move(a));
  }
  return out;
}

void RefboxExport::write(const std::string& path, const std::string& stem) const {
  std::vector<ZipEntry> z;
  for (auto& [name, data] : entries(stem)) z.push_back({name, data});
  write_zip(path, z, options_.epoch0_ms / 1000);
}

}  // namespace mslsim::refbox
