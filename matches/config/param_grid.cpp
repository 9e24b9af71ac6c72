#include "matches/config/param_grid.h"

#include <charconv>

namespace mslsim {

using nlohmann::json;

std::vector<GridPoint> grid_points(const std::vector<GridParam>& params) {
  std::vector<GridPoint> grid{{}};
  for (const auto& p : params) {
    std::vector<GridPoint> next;
    for (const auto& row : grid)
      for (const auto& v : p.values) {
        auto r = row;
        r.emplace_back(p.key, v);
        next.push_back(std::move(r));
      }
    grid = std::move(next);
  }
  return grid;
}

namespace {

// A value as a person writes it in --param or --vary: strings bare, numbers in their shortest
// text that reads back as the same double (2, 0.25), anything else as JSON (true).
std::string value_text(const json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (!v.is_number_float()) return v.dump();
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v.get<double>());
  return std::string(buf, r.ptr);
}

}  // namespace

std::string grid_point_label(const GridPoint& point) {
  std::string out;
  for (const auto& [key, value] : point)
    out += (out.empty() ? "" : ",") + key + "=" + value_text(value);
  return out;
}

}  // namespace mslsim
