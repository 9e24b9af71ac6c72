#include "tools/field_view.h"

#include <cmath>
#include <numbers>

#include "engine/engine.h"
#include "matches/config/config.h"

namespace mslsim::tools {
namespace {

using nlohmann::json;

constexpr int kArcSegmentsPerQuarter = 12;  // 7.5 degree chords: smooth at any drawn scale

double metres(const json& field, const char* key, double fallback) {
  auto it = field.find(key);
  if (it == field.end()) return fallback;
  if (!it->is_number() || !std::isfinite(it->get<double>()) || it->get<double>() < 0.0)
    throw InputError(std::string("field.") + key +
                     ": expected a non-negative number of metres, got " + it->dump());
  return it->get<double>();
}

// Points of the circle (cx, cy, r) from angle a0 to a1 (world angles, counter-clockwise from +x).
std::vector<WorldPoint> arc(double cx, double cy, double r, double a0, double a1) {
  const int n =
      std::max(2, static_cast<int>(std::ceil(std::abs(a1 - a0) / (0.5 * std::numbers::pi) *
                                             kArcSegmentsPerQuarter)));
  std::vector<WorldPoint> p;
  for (int i = 0; i <= n; ++i) {
    const double a = a0 + (a1 - a0) * i / n;
    p.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
  }
  return p;
}

std::vector<WorldPoint> box(double x0, double x1, double y0, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

}  // namespace

FieldGeometry field_from_json(const json& field) {
  if (!field.is_object()) throw InputError("field: expected an object of lengths in metres");
  const FieldGeometry d = kFieldMsl2024;
  FieldGeometry f = d;
  const std::string preset = field.value("preset", std::string());
  f.preset = preset == kFieldMsl2016.preset ? kFieldMsl2016.preset
             : preset == d.preset           ? d.preset
                                            : "";
  f.length = metres(field, "length", d.length);
  f.width = metres(field, "width", d.width);
  f.border = metres(field, "border", d.border);
  f.goal_width = metres(field, "goal_width", d.goal_width);
  f.goal_height = metres(field, "goal_height", d.goal_height);
  f.goal_depth = metres(field, "goal_depth", d.goal_depth);
  f.goal_post_radius = metres(field, "goal_post_radius", d.goal_post_radius);
  f.penalty_area_depth = metres(field, "penalty_area_depth", d.penalty_area_depth);
  f.penalty_area_width = metres(field, "penalty_area_width", d.penalty_area_width);
  f.goal_area_depth = metres(field, "goal_area_depth", d.goal_area_depth);
  f.goal_area_width = metres(field, "goal_area_width", d.goal_area_width);
  f.penalty_mark = metres(field, "penalty_mark", d.penalty_mark);
  f.centre_circle_radius = metres(field, "centre_circle_radius", d.centre_circle_radius);
  f.corner_arc_radius = metres(field, "corner_arc_radius", d.corner_arc_radius);
  f.line_width = metres(field, "line_width", d.line_width);
  if (f.length <= 0.0 || f.width <= 0.0)
    throw InputError("field: length and width must be positive");
  return f;
}

FieldView::FieldView(const FieldGeometry& f, double pixels_per_metre, double margin_m)
    : ppm_(pixels_per_metre) {
  const double half_x = f.half_width() + f.border + margin_m;
  const double half_y = f.half_length() + std::max(f.border, f.goal_depth) + margin_m;
  // The box's corners through the axes; a rotation by a multiple of 90 degrees keeps it a box.
  u_min_ = v_min_ = 1e300;
  u_max_ = v_max_ = -1e300;
  for (double x : {-half_x, half_x})
    for (double y : {-half_y, half_y}) {
      const double u = kAxisU[0] * x + kAxisU[1] * y, v = kAxisV[0] * x + kAxisV[1] * y;
      u_min_ = std::min(u_min_, u);
      u_max_ = std::max(u_max_, u);
      v_min_ = std::min(v_min_, v);
      v_max_ = std::max(v_max_, v);
    }
}

ScreenPoint FieldView::to_screen(double x, double y) const {
  return {(kAxisU[0] * x + kAxisU[1] * y - u_min_) * ppm_,
          (kAxisV[0] * x + kAxisV[1] * y - v_min_) * ppm_};
}

json FieldView::to_json() const {
  return {{"axes", {{"u", kAxisU}, {"v", kAxisV}}},
          {"u_min", u_min_},
          {"u_max", u_max_},
          {"v_min", v_min_},
          {"v_max", v_max_}};
}

double logged_ball_radius(const json& header) {
  constexpr double kFifaBallRadius = 0.11;  // m
  const json* node = &header;
  for (const char* key : {"config", "ball", "radius"}) {
    if (!node->is_object() || !node->contains(key)) return kFifaBallRadius;
    node = &(*node)[key];
  }
  return node->is_number() && node->get<double>() > 0.0 ? node->get<double>() : kFifaBallRadius;
}

std::vector<WorldPoint> housing_in_world(double x, double y, double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  std::vector<WorldPoint> p;
  for (const auto& v : engine::kHousingOutline)
    p.push_back({x + c * v.x - s * v.y, y + s * v.x + c * v.y});
  return p;
}

json housing_to_json() {
  json outline = json::array();
  for (const auto& v : engine::kHousingOutline) outline.push_back({v.x, v.y});
  return {{"outline", outline},
          {"mouth", {engine::kMouth.x, engine::kMouth.y}},
          {"front_face", engine::kFrontFace}};
}

std::vector<FieldShape> field_shapes(const FieldGeometry& f) {
  using K = FieldShape::Kind;
  const double hw = f.half_width(), hl = f.half_length(), pi = std::numbers::pi;
  std::vector<FieldShape> s;
  s.push_back({K::Surface, "border",
               box(-hw - f.border, hw + f.border, -hl - f.border, hl + f.border), true, 0});
  s.push_back({K::Surface, "field", box(-hw, hw, -hl, hl), true, 0});
  for (int side : {-1, 1}) {  // the nets behind the goal lines: home's at -y
    const double gl = side * hl, back = side * (hl + f.goal_depth);
    s.push_back(
        {K::Surface, side < 0 ? "net_home" : "net_away",
         box(-0.5 * f.goal_width, 0.5 * f.goal_width, std::min(gl, back), std::max(gl, back)), true,
         0});
  }
  s.push_back({K::Line, "line", box(-hw, hw, -hl, hl), true, 0});
  s.push_back({K::Line, "line", {{-hw, 0.0}, {hw, 0.0}}, false, 0});
  s.push_back({K::Line, "line", arc(0, 0, f.centre_circle_radius, 0, 2 * pi), true, 0});
  s.push_back({K::Dot, "mark", {{0.0, 0.0}}, false, 1.5 * f.line_width});
  for (int side : {-1, 1}) {
    const double gl = side * hl;
    auto area = [&](double depth, double width) {
      const double inner = gl - side * depth;
      return std::vector<WorldPoint>{
          {-0.5 * width, gl}, {-0.5 * width, inner}, {0.5 * width, inner}, {0.5 * width, gl}};
    };
    s.push_back({K::Line, "line", area(f.penalty_area_depth, f.penalty_area_width), false, 0});
    s.push_back({K::Line, "line", area(f.goal_area_depth, f.goal_area_width), false, 0});
    s.push_back({K::Dot, "mark", {{0.0, gl - side * f.penalty_mark}}, false, 1.5 * f.line_width});
    for (int xs : {-1, 1}) {  // the corner arc, a quarter circle inside the field
      // From the corner, into the field along the goal line (a0), round to along the touch line.
      const double a0 = xs > 0 ? pi : 0.0, along_touch = side > 0 ? -0.5 * pi : 0.5 * pi;
      const double a1 = a0 + std::remainder(along_touch - a0, 2 * pi);
      s.push_back({K::Line, "line", arc(xs * hw, gl, f.corner_arc_radius, a0, a1), false, 0});
    }
    for (int xs : {-1, 1})
      s.push_back({K::Dot,
                   "post",
                   {{xs * (0.5 * f.goal_width + f.goal_post_radius), gl}},
                   false,
                   f.goal_post_radius});
  }
  return s;
}

json field_shapes_to_json(const std::vector<FieldShape>& shapes) {
  json out = json::array();
  for (const auto& s : shapes) {
    const char* kind = s.kind == FieldShape::Kind::Surface ? "surface"
                       : s.kind == FieldShape::Kind::Line  ? "line"
                                                           : "dot";
    json points = json::array();
    for (const auto& p : s.points)
      points.push_back({std::round(p[0] * 1e4) / 1e4, std::round(p[1] * 1e4) / 1e4});
    json j = {{"kind", kind}, {"name", s.name}, {"points", points}};
    if (s.closed) j["closed"] = true;
    if (s.kind == FieldShape::Kind::Dot) j["radius"] = s.radius;
    out.push_back(std::move(j));
  }
  return out;
}

}  // namespace mslsim::tools
