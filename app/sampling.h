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
// docs/analysis.md), and c0 is the speed the sampling must resolve. The fronts and the global
// estimators read the static packing only (analysis/global_field.h): vy detrended by a centred
// running median of ±16 samples, bins flowing down faster than 5 % of the free-fall speed
// v_G = sqrt(2 G d) masked (±4 bins, held 32 samples), and each stack block's simultaneous part removed.
inline analysis::TrackerConfig tracker_config(const Scene& s) {
  analysis::TrackerConfig t;
  const double c0 = std::sqrt(s.sim.youngs_modulus_pa / s.sim.density_kg_per_m3);
  const double grain_speed_m_per_s = std::sqrt(2.0 * s.sim.gravity_m_per_s2() * s.sim.diameter_m);
  t.min_front_speed_m_per_s = 0.1 * c0;
  t.expected_speed_m_per_s = c0;
  t.detrend_half_window_samples = 16;
  t.flow_mask_speed_m_per_s = 0.05 * grain_speed_m_per_s;
  t.flow_mask_margin_bins = 4;
  t.flow_mask_hold_samples = 32;
  t.remove_block_mean = true;
  t.track_global_field = true;
  return t;
}

}  // namespace silo::app
