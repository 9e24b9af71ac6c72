// Field dimensions of the MSL rulebooks (docs/design.md §3b). Part of the header-only `messages`
// target: agents know the field they play on without reading the engine's truth.
// Global frame: the field's length runs along y (home goal at y = -length/2, away goal at
// y = +length/2), its width along x.
#pragma once

#include <optional>
#include <string_view>

namespace mslsim {

struct FieldGeometry {
  std::string_view preset;
  double length = 0.0;                // goal line to goal line, m
  double width = 0.0;                 // touch line to touch line, m
  double border = 0.0;                // safety border outside the lines where robots may drive, m
  double goal_width = 0.0;            // inner width between the posts, m
  double goal_height = 0.0;           // crossbar height (underside), m
  double goal_depth = 0.0;            // depth of the goal behind the goal line (net), m
  double goal_post_radius = 0.0;      // posts modelled as cylinders, m
  double penalty_area_depth = 0.0;    // from the goal line into the field, m
  double penalty_area_width = 0.0;    // m
  double goal_area_depth = 0.0;       // m
  double goal_area_width = 0.0;       // m
  double penalty_mark = 0.0;          // distance of the penalty mark from the goal line, m
  double centre_circle_radius = 0.0;  // m
  double corner_arc_radius = 0.0;     // m
  double line_width = 0.0;            // lines belong to the areas they bound, m

  double half_length() const { return 0.5 * length; }
  double half_width() const { return 0.5 * width; }
};

// MSL Rules & Regulations 2023/2024: 22 x 14 m field, 2.4 m goal, 1.0 m safety border.
inline constexpr FieldGeometry kFieldMsl2024{
    .preset = "msl2024",
    .length = 22.0,
    .width = 14.0,
    .border = 1.0,
    .goal_width = 2.4,
    .goal_height = 1.0,
    .goal_depth =
        0.6,  // rulebook: net at least 0.5 m behind the line; MSL goals are built ~0.6 m deep
    .goal_post_radius = 0.0625,  // 0.125 m posts, the line width
    .penalty_area_depth = 2.25,
    .penalty_area_width = 6.9,
    .goal_area_depth = 0.75,
    .goal_area_width = 3.9,
    .penalty_mark = 3.6,
    .centre_circle_radius = 2.0,
    .corner_arc_radius = 0.75,
    .line_width = 0.125,
};

// MSL Rules & Regulations 2016 (the 18 x 12 m field of the thesis' era): 2.0 m goal, 1.5 m border.
inline constexpr FieldGeometry kFieldMsl2016{
    .preset = "msl2016",
    .length = 18.0,
    .width = 12.0,
    .border = 1.5,
    .goal_width = 2.0,
    .goal_height = 1.0,
    .goal_depth = 0.6,
    .goal_post_radius = 0.0625,
    .penalty_area_depth = 2.25,
    .penalty_area_width = 6.5,
    .goal_area_depth = 0.75,
    .goal_area_width = 3.5,
    .penalty_mark = 3.0,
    .centre_circle_radius = 2.0,
    .corner_arc_radius = 0.75,
    .line_width = 0.125,
};

inline std::optional<FieldGeometry> field_preset(std::string_view name) {
  if (name == kFieldMsl2024.preset) return kFieldMsl2024;
  if (name == kFieldMsl2016.preset) return kFieldMsl2016;
  return std::nullopt;
}

}  // namespace mslsim
