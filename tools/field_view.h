// The one picture of the world that `render` (SVG) and `replay` (the HTML page) share: how the
// world maps to the screen, the field's drawing and the robot housing, all in world metres.
//
// The field lies with its length across the screen: global +y (the home team's attack,
// docs/design.md §2) points right and global +x points down. On a screen whose v axis points down
// that is the world turned by -90 degrees, a rotation and no mirror (docs/design.md §5c): a
// counter-clockwise turn in the world, from +x towards +y, is a counter-clockwise turn on the
// screen, from down towards right. The replay page takes these axes from to_json() and never
// restates them.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "messages/field_geometry.h"

namespace mslsim::tools {

using WorldPoint = std::array<double, 2>;  // global (x, y), m

// Screen metres from the world origin: u to the right, v down (the rotation above).
inline constexpr WorldPoint kAxisU = {0.0, 1.0};  // u = 0 x + 1 y
inline constexpr WorldPoint kAxisV = {1.0, 0.0};  // v = 1 x + 0 y

// Ground drawn beyond the safety border in every picture, m.
inline constexpr double kViewMargin = 0.3;

// The ball's radius in a log header's resolved configuration (ball.radius); a FIFA size 5 ball
// (0.11 m, docs/design.md §3) for a log that has none.
double logged_ball_radius(const nlohmann::json& header);

// Team colours of every picture (and the legend's).
inline constexpr const char* kHomeColour = "#1f5fd6";
inline constexpr const char* kAwayColour = "#d62f8c";

struct ScreenPoint {
  double u = 0.0;  // pixels right of the picture's left edge
  double v = 0.0;  // pixels down from its top edge
};

// The field block of a log header (docs/design.md §5): every key present is read; a missing one
// takes the msl2024 preset's value, so that a log of another tool still draws. InputError naming
// the key when one is not a positive number.
FieldGeometry field_from_json(const nlohmann::json& field);

class FieldView {
 public:
  // The field, its safety border and the goal nets, with `margin_m` more on every side.
  FieldView(const FieldGeometry& field, double pixels_per_metre, double margin_m);
  ScreenPoint to_screen(double x, double y) const;
  ScreenPoint to_screen(const WorldPoint& p) const { return to_screen(p[0], p[1]); }
  double pixels(double metres) const { return metres * ppm_; }
  double width_px() const { return (u_max_ - u_min_) * ppm_; }
  double height_px() const { return (v_max_ - v_min_) * ppm_; }
  // {"axes": {"u": [0, 1], "v": [1, 0]}, "u_min", "u_max", "v_min", "v_max"} (screen metres): the
  // page fits this box into its canvas with one scale and these axes.
  nlohmann::json to_json() const;

 private:
  double ppm_;
  double u_min_, u_max_, v_min_, v_max_;
};

// A robot's housing (docs/design.md §3, engine::kHousingOutline) placed at (x, y) with heading
// theta.
std::vector<WorldPoint> housing_in_world(double x, double y, double theta);
// The housing outline in the robot frame (x forward to the mouth), for the page.
nlohmann::json housing_to_json();

// One piece of the field's drawing.
struct FieldShape {
  enum class Kind { Surface, Line, Dot };
  Kind kind = Kind::Line;
  std::string name;  // "border", "field", "net_home", "net_away", "post", "line", "mark"
  std::vector<WorldPoint> points;  // a polygon (surface), a polyline (line) or the centre (dot)
  bool closed = false;             // a line that returns to its first point
  double radius = 0.0;             // a dot's, m
};

// The field from the ground up: border, field, lines (boundary, halfway line, centre circle,
// penalty and goal areas, corner arcs), marks, goal nets and posts. Arcs are polylines.
std::vector<FieldShape> field_shapes(const FieldGeometry& field);
nlohmann::json field_shapes_to_json(const std::vector<FieldShape>& shapes);

}  // namespace mslsim::tools
