// The thesis' COR experiment [§3.3.2.3] in simulation: a static robot, the ball shot at one of
// its push surfaces from 2 m, e_n (and e_t when oblique) measured from the ball's trajectory
// just before and after the impact, as the thesis did with its high-speed camera.
#pragma once

#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "matches/config/config.h"

namespace mslsim {

struct CorExperimentOptions {
  std::vector<double> speeds;  // ball speed just before the impact, m/s (> 0)
  double angle_deg = 0.0;      // incoming angle from the surface normal; 0 = perpendicular
  int face = 2;  // housing face shot at (engine::kHousingOutline), a flat push surface
  std::uint64_t seed = 1;
};

// The result `mslsim.experiment.cor/1`: rows {speed_in, speed_out, e_n, e_t} (e_t null when
// perpendicular). Throws InputError naming the flag for bad options.
nlohmann::json experiment_cor(const Config& config, const CorExperimentOptions& options);

}  // namespace mslsim
