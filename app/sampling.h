// The spacetime sampling interval of a scene: output.sample_interval_s, or (when 0) the interval
// at which a front moving at c0 = sqrt(E/rho) advances at most 2 height bins, in whole steps.
#pragma once
#include <algorithm>
#include <cmath>

#include "analysis/spacetime.h"
#include "analysis/wave_report.h"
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

// The tracker's settings for a scene: fronts slower than a tenth of c0 are not pressure fronts
// (a rising edge of the flowing zone moves at a few m/s and would otherwise be tracked as one;
// docs/analysis.md), and c0 is the speed the sampling must resolve.
inline analysis::TrackerConfig tracker_config(const Scene& s) {
  analysis::TrackerConfig t;
  const double c0 = std::sqrt(s.sim.youngs_modulus_pa / s.sim.density_kg_per_m3);
  t.min_front_speed_m_per_s = 0.1 * c0;
  t.expected_speed_m_per_s = c0;
  return t;
}

}  // namespace silo::app
