// The spacetime sampling interval of a scene: output.sample_interval_s, or (when 0) the interval
// at which a front moving at c0 = sqrt(E/rho) advances at most 2 height bins, in whole steps.
#pragma once
#include <algorithm>
#include <cmath>

#include "analysis/spacetime.h"
#include "app/scene.h"

namespace silo::app {

inline int sample_every_steps(const Scene& s) {
  double interval = s.output.sample_interval_s;
  if (interval <= 0) {
    const double c0 = std::sqrt(s.sim.youngs_modulus_pa / s.sim.density_kg_per_m3);
    interval = analysis::recommended_sample_interval_s(c0, s.output.bin_height_m, s.sim.dt_s);
  }
  return std::max(1, static_cast<int>(std::lround(interval / s.sim.dt_s)));
}

}  // namespace silo::app
