// The spacetime sampling interval of a scene: output.sample_interval_s, or (when 0) the interval
// at which a front moving at c0 = sqrt(E/rho) advances at most 2 height bins, in whole steps.
#pragma once
#include <algorithm>
#include <cmath>

#include "analysis/derived.h"
#include "analysis/run_wave_config.h"
#include "analysis/spacetime.h"
#include "analysis/wave_report.h"
#include "app/scene.h"

namespace silo::app {

inline int sample_every_steps(const Scene& s) {
  double interval = s.output.sample_interval_s;
  if (interval <= 0) {
    interval = analysis::recommended_sample_interval_s(analysis::derived(s.sim).c0_m_per_s, s.output.bin_height_m, s.sim.dt_s);
  }
  return std::max(1, static_cast<int>(std::lround(interval / s.sim.dt_s)));
}

// The wave analyses of a real run (analysis/run_wave_config.h): the flow waves (the paper's c, f, λ)
// and the opening front with the static-packing traces above the flowing zone.
// opening_time_s: when the plug was removed, on the run's clock (0 for `silo run`, whose clock starts
// at the opening; the GUI's clock runs from the settled packing).
// sample_interval_s: the field's (NaN: the scene's own, sample_every_steps · dt); the windows are
// stated at silo's rule interval for the scene's c0 (analysis/run_wave_config.h).
inline analysis::WaveScales wave_scales(const Scene& s, double opening_time_s = 0, double sample_interval_s = analysis::kNaN) {
  analysis::WaveScales w = analysis::wave_scales(analysis::derived(s.sim), s.sim.outlet_width_m);
  w.opening_time_s = opening_time_s;
  w.sample_interval_s = sample_interval_s > 0 ? sample_interval_s : sample_every_steps(s) * s.sim.dt_s;
  w.reference_interval_s = analysis::recommended_sample_interval_s(w.c0_m_per_s, s.output.bin_height_m, s.sim.dt_s);
  return w;
}
inline analysis::TrackerConfig flow_wave_config(const Scene& s, double opening_time_s = 0, double sample_interval_s = analysis::kNaN) {
  return analysis::flow_wave_config(wave_scales(s, opening_time_s, sample_interval_s));
}
inline analysis::TrackerConfig static_front_config(const Scene& s, double opening_time_s = 0, double sample_interval_s = analysis::kNaN) {
  return analysis::static_front_config(wave_scales(s, opening_time_s, sample_interval_s));
}
// The run's headline waves (the GUI's tracker, silo accuracy): the flow waves.
inline analysis::TrackerConfig tracker_config(const Scene& s) { return flow_wave_config(s); }

}  // namespace silo::app
