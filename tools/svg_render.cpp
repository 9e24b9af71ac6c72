#include "tools/svg_render.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <sstream>

#include "engine/engine.h"
#include "tools/field_view.h"
#include "tools/log_fields.h"
#include "tools/svg_legend.h"
#include "tools/svg_text.h"

namespace mslsim::tools {
namespace {

using nlohmann::json;

constexpr double kLabelFont = 11.0;   // px
constexpr double kCharWidth = 0.62;   // of the font size: DejaVu Sans' mean advance
constexpr double kRobotReach = 0.33;  // m: the housing's circumradius (0.30) and a little

std::string points(const FieldView& view, const std::vector<WorldPoint>& world) {
  std::string s;
  for (const auto& p : world) {
    const ScreenPoint q = view.to_screen(p);
    s += fmt(q.u) + "," + fmt(q.v) + " ";
  }
  return s;
}

std::string role_short(const std::string& role) {
  static const std::array<std::pair<const char*, const char*>, 6> kShort = {
      {{"goalkeeper", "GK"},
       {"attacker_main", "AM"},
       {"attacker_assist", "AA"},
       {"defender_main", "DM"},
       {"defender_assist", "DA"},
       {"defender_assist_2", "DA2"}}};
  for (const auto& [name, code] : kShort)
    if (role == name) return code;
  return role;
}

std::string team_name(const json& header, const std::string& team) {
  if (header.contains("teams") && header["teams"].is_object() && header["teams"].contains(team)) {
    const std::string n = str(header["teams"][team], "name");
    if (!n.empty()) return n;
  }
  return team;
}

struct Box {
  double u, v, w, h;
  bool overlaps(const Box& o) const {
    return u < o.u + o.w && o.u < u + w && v < o.v + o.h && o.v < v + h;
  }
};

void draw_field(std::ostream& o, const FieldView& view, const FieldGeometry& field) {
  for (const auto& s : field_shapes(field)) {
    if (s.kind == FieldShape::Kind::Surface) {
      const bool net = s.name.rfind("net", 0) == 0;
      o << "<polygon points=\"" << points(view, s.points) << "\" fill=\""
        << (s.name == "border" ? "#2f7a35"
            : net              ? "#f0f0f0"
                               : "#3a9142")
        << "\"" << (net ? " fill-opacity=\"0.55\" stroke=\"#f4f4f4\" stroke-width=\"2\"" : "")
        << "/>\n";
    } else if (s.kind == FieldShape::Kind::Line) {
      o << "<" << (s.closed ? "polygon" : "polyline") << " points=\"" << points(view, s.points)
        << "\" fill=\"none\" stroke=\"white\" stroke-linejoin=\"round\" stroke-width=\""
        << fmt(std::max(1.0, view.pixels(field.line_width))) << "\"/>\n";
    } else {
      const ScreenPoint c = view.to_screen(s.points.front());
      o << "<circle cx=\"" << fmt(c.u) << "\" cy=\"" << fmt(c.v) << "\" r=\""
        << fmt(std::max(2.0, view.pixels(s.radius))) << "\" fill=\"white\""
        << (s.name == "post" ? " stroke=\"#333\"" : "") << "/>\n";
    }
  }
}

// Which way each team plays (docs/design.md §2: home attacks +y all match), in the border at -x.
void draw_directions(std::ostream& o, const FieldView& view, const FieldGeometry& field,
                     const json& header) {
  const double x = -field.half_width() - 0.5 * field.border;
  for (const auto& [team, sign] : {std::pair<std::string, double>{"home", 1.0}, {"away", -1.0}}) {
    const ScreenPoint a = view.to_screen(x, sign * 1.0), b = view.to_screen(x, sign * 4.0);
    const char* colour = team == "home" ? kHomeColour : kAwayColour;
    const double du = b.u - a.u, dv = b.v - a.v, len = std::hypot(du, dv), eu = du / len,
                 ev = dv / len;
    o << "<line x1=\"" << fmt(a.u) << "\" y1=\"" << fmt(a.v) << "\" x2=\"" << fmt(b.u) << "\" y2=\""
      << fmt(b.v) << "\" stroke=\"" << colour << "\" stroke-width=\"3\"/>\n";
    o << "<polygon points=\"" << fmt(b.u + 8 * eu) << "," << fmt(b.v + 8 * ev) << " "
      << fmt(b.u - 6 * eu - 6 * ev) << "," << fmt(b.v - 6 * ev + 6 * eu) << " "
      << fmt(b.u - 6 * eu + 6 * ev) << "," << fmt(b.v - 6 * ev - 6 * eu) << "\" fill=\"" << colour
      << "\"/>\n";
    o << "<text x=\"" << fmt(b.u + 14 * eu) << "\" y=\"" << fmt(b.v + 14 * ev + 4)
      << "\" font-size=\"13\" font-weight=\"bold\""
      << " fill=\"white\" text-anchor=\"" << (eu > 0 ? "start" : "end") << "\">"
      << escape(team_name(header, team)) << " attacks</text>\n";
  }
}

ScreenPoint draw_robot(std::ostream& o, const FieldView& view, const json& r) {
  const bool home = str(r, "team") != "away";
  const double x = num(r, "x"), y = num(r, "y"), theta = num(r, "theta");
  const auto outline = housing_in_world(x, y, theta);
  o << "<polygon points=\"" << points(view, outline) << "\" fill=\""
    << (home ? kHomeColour : kAwayColour)
    << "\" stroke=\"#111\" stroke-width=\"1.5\" stroke-linejoin=\"round\"/>\n";
  // The front face (the ball mouth, docs/design.md §3) drawn thick: the heading at a glance.
  const ScreenPoint f0 = view.to_screen(outline[engine::kFrontFace]);
  const ScreenPoint f1 = view.to_screen(outline[(engine::kFrontFace + 1) % engine::kHousingFaces]);
  o << "<line x1=\"" << fmt(f0.u) << "\" y1=\"" << fmt(f0.v) << "\" x2=\"" << fmt(f1.u)
    << "\" y2=\"" << fmt(f1.v)
    << "\" stroke=\"#ffd54f\" stroke-width=\"4\" stroke-linecap=\"round\"/>\n";
  const ScreenPoint c = view.to_screen(x, y);
  if (r.value("has_ball", false))
    o << "<circle cx=\"" << fmt(c.u) << "\" cy=\"" << fmt(c.v) << "\" r=\""
      << fmt(view.pixels(0.36)) << "\" fill=\"none\" stroke=\"#ffd54f\" stroke-width=\"2\"/>\n";
  o << "<text x=\"" << fmt(c.u) << "\" y=\"" << fmt(c.v)
    << "\" dominant-baseline=\"central\" font-size=\"" << fmt(std::max(10.0, view.pixels(0.28)))
    << "\" fill=\"white\" text-anchor=\"middle\" font-weight=\"bold\">" << r.value("id", 0)
    << "</text>\n";
  return c;
}

// The ball: its shadow on the floor and the ball raised by its height, larger as it flies.
Box draw_ball(std::ostream& o, const FieldView& view, const json& b, double radius) {
  const ScreenPoint c = view.to_screen(num(b, "x"), num(b, "y"));
  const double z = num(b, "z"), r = view.pixels(radius), lift = view.pixels(z),
               grow = 1 + std::min(1.0, z / 2);
  o << "<ellipse cx=\"" << fmt(c.u) << "\" cy=\"" << fmt(c.v) << "\" rx=\"" << fmt(r) << "\" ry=\""
    << fmt(0.8 * r) << "\" fill=\"black\" fill-opacity=\"0.35\"/>\n";
  if (z > 0.02)
    o << "<line x1=\"" << fmt(c.u) << "\" y1=\"" << fmt(c.v) << "\" x2=\"" << fmt(c.u) << "\" y2=\""
      << fmt(c.v - lift) << "\" stroke=\"black\" stroke-opacity=\"0.4\"/>\n";
  o << "<circle cx=\"" << fmt(c.u) << "\" cy=\"" << fmt(c.v - lift) << "\" r=\""
    << fmt(std::max(3.0, r * grow)) << "\" fill=\"#ff8c00\" stroke=\"#222\" stroke-width=\"1\"/>\n";
  if (z > 0.01)
    o << "<text x=\"" << fmt(c.u + r * grow + 4) << "\" y=\"" << fmt(c.v - lift + 4)
      << "\" font-size=\"12\""
      << " fill=\"white\">z=" << fmt(z) << " m</text>\n";
  return {c.u - 6, c.v - lift - 6, 12, 12};
}

// Each label at the first place of a ring round its robot that overlaps no robot, the ball or a
// label already placed and stays inside the picture; none when no place is free.
void draw_labels(std::ostream& o, const FieldView& view, const json& robots,
                 const std::vector<ScreenPoint>& centres, std::vector<Box> blocked) {
  const double reach = view.pixels(kRobotReach), h = kLabelFont + 4, pi = 3.14159265358979323846;
  for (std::size_t k = 0; k < centres.size(); ++k) {
    const json& r = robots[k];
    std::string text = role_short(str(r, "role"));
    const std::string action = str(r, "action");
    if (!action.empty()) text += (text.empty() ? "" : " ") + action;
    if (text.empty()) continue;
    const double w = kCharWidth * kLabelFont * static_cast<double>(text.size()) + 8;
    std::optional<Box> box;
    for (double ring : {1.0, 1.6, 2.3, 3.1}) {
      for (int a = 0; a < 12 && !box; ++a) {
        const double ang = pi / 2 + a * pi / 6;  // below first, then round
        const Box cand{centres[k].u + std::cos(ang) * (reach * ring + w / 2) - w / 2,
                       centres[k].v + std::sin(ang) * (reach * ring + h / 2) - h / 2, w, h};
        if (cand.u < 1 || cand.v < 1 || cand.u + w > view.width_px() - 1 ||
            cand.v + h > view.height_px() - 1)
          continue;
        if (std::any_of(blocked.begin(), blocked.end(),
                        [&](const Box& b) { return b.overlaps(cand); }))
          continue;
        box = cand;
      }
      if (box) break;
    }
    if (!box) continue;
    blocked.push_back(*box);
    const double mu = box->u + w / 2, mv = box->v + h / 2;
    if (std::hypot(mu - centres[k].u, mv - centres[k].v) > reach * 1.6 + w / 2)
      o << "<line x1=\"" << fmt(centres[k].u) << "\" y1=\"" << fmt(centres[k].v) << "\" x2=\""
        << fmt(mu) << "\" y2=\"" << fmt(mv) << "\" stroke=\"white\" stroke-opacity=\"0.7\"/>\n";
    o << "<rect x=\"" << fmt(box->u) << "\" y=\"" << fmt(box->v) << "\" width=\"" << fmt(w)
      << "\" height=\"" << fmt(h) << "\" fill=\"#14181e\" fill-opacity=\"0.78\"/>\n";
    o << "<text x=\"" << fmt(box->u + 4) << "\" y=\"" << fmt(box->v + h - 4) << "\" font-size=\""
      << fmt(kLabelFont) << "\" fill=\"" << (str(r, "team") == "away" ? "#ffc4e3" : "#bcd2ff")
      << "\">" << escape(text) << "</text>\n";
  }
}

// The legend's entries: each team with its colour and the way it attacks, the score, the time
// and play mode, the key to the labels (laid out by tools/svg_legend.h).
std::vector<LegendEntry> legend_entries(const SvgScene& s) {
  std::vector<LegendEntry> out;
  for (const auto& [team, arrow] :
       {std::pair<std::string, const char*>{"home", "attacks \xE2\x86\x92 (+y)"},
        {"away", "attacks \xE2\x86\x90 (\xE2\x88\x92y)"}})
    out.push_back({team_name(s.header, team) + " (" + team + ") " + arrow, 13.0, "white", false,
                   team == "home" ? kHomeColour : kAwayColour});
  out.push_back({team_name(s.header, "home") + " " + std::to_string(s.home_goals) +
                     " \xE2\x80\x93 " + std::to_string(s.away_goals) + " " +
                     team_name(s.header, "away"),
                 18.0, "white", true, ""});
  std::string line = "t = " + fmt(num(s.frame, "t")) + " s \xC2\xB7 " + str(s.frame, "play_mode");
  if (s.header.contains("episode"))
    line += " \xC2\xB7 corner episode " + s.header["episode"].dump();
  if (s.header.contains("strategy") && s.header["strategy"].is_string())
    line += ", strategy " + str(s.header, "strategy");
  out.push_back({line, 12.0, "#c7d0d9", false, ""});
  out.push_back(
      {"labels: GK goalkeeper, AM/AA attacker main/assist, DM/DA/DA2 defender main/assists; yellow "
       "edge: the front face",
       12.0, "#c7d0d9", false, ""});
  return out;
}

}  // namespace

SvgScene scene_at(MatchLogReader& log, double t) {
  SvgScene s;
  s.header = log.header();
  json record;
  std::vector<double> home_goals, away_goals;
  while (log.next(record)) {
    const std::string& type = record["type"].get_ref<const std::string&>();
    if (type == "frame") {
      if (!s.frame.is_null() && record["t"].get<double>() > t) break;
      s.frame = std::move(record);
    } else if (type == "event" && str(record, "kind") == "goal" && record.value("valid", true)) {
      (str(record, "team") == "away" ? away_goals : home_goals).push_back(num(record, "t"));
    }
  }
  if (s.frame.is_null()) throw InputError("log file '" + log.path() + "': no frames to draw");
  const double shown = num(s.frame, "t");
  auto until = [&](const std::vector<double>& goals) {
    return static_cast<int>(
        std::count_if(goals.begin(), goals.end(), [&](double g) { return g <= shown + 1e-9; }));
  };
  s.home_goals = until(home_goals);
  s.away_goals = until(away_goals);
  return s;
}

std::string render_frame_svg(const SvgScene& s, const SvgOptions& options) {
  const FieldGeometry field =
      field_from_json(s.header.contains("field") ? s.header["field"] : json::object());
  const FieldView view(field, options.pixels_per_metre, kViewMargin);
  const LegendLayout legend = layout_legend(legend_entries(s), view.width_px());
  const double height = view.height_px() + legend.height;
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << fmt(view.width_px())
    << "\" height=\"" << fmt(height) << "\" viewBox=\"0 0 " << fmt(view.width_px()) << " "
    << fmt(height) << "\" font-family=\"DejaVu Sans, Liberation Sans, Arial, sans-serif\">\n";
  o << "<rect x=\"0\" y=\"0\" width=\"" << fmt(view.width_px()) << "\" height=\""
    << fmt(view.height_px()) << "\" fill=\"#24552a\"/>\n";
  draw_field(o, view, field);
  draw_directions(o, view, field, s.header);
  const json robots = s.frame.contains("robots") && s.frame["robots"].is_array() ? s.frame["robots"]
                                                                                 : json::array();
  std::vector<ScreenPoint> centres;
  for (const auto& r : robots) centres.push_back(draw_robot(o, view, r));
  std::vector<Box> blocked;
  const double reach = view.pixels(kRobotReach);
  for (const auto& c : centres) blocked.push_back({c.u - reach, c.v - reach, 2 * reach, 2 * reach});
  if (s.frame.contains("ball") && s.frame["ball"].is_object()) {
    blocked.push_back(draw_ball(o, view, s.frame["ball"], logged_ball_radius(s.header)));
  }
  if (options.labels) draw_labels(o, view, robots, centres, blocked);
  o << legend_svg(legend, view.height_px(), view.width_px());
  o << "</svg>\n";
  return o.str();
}

}  // namespace mslsim::tools
