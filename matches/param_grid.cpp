#include "matches/param_grid.h"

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

std::string grid_point_label(const GridPoint& point) {
  std::string out;
  for (const auto& [key, value] : point) out += (out.empty() ? "" : ",") + key + "=" + value.dump();
  return out;
}

}  // namespace mslsim
