#include "analysis/run_wave_config.h"

#include <algorithm>
#include <cmath>

namespace silo::analysis {

namespace {
// What every real-run configuration shares: the speed and causality limits, the noise floor, the
// detrended field (vy minus the centred running median of ±16 samples, bins flowing faster than
// 5 % of v_G telling the two regions apart) and the fronts found in that same field.
// Windows in samples at the reference interval (WaveScales), kept at their length in seconds for a
// field sampled otherwise: at the paper scene's E = 1e7 the reference is 0.6 ms and the ±16-sample
// detrend ±9.6 ms; a LAMMPS record of the same drain at 1, 2 and 4 ms gave flow-wave speeds of 471,
// 430 and 363 m/s with ±16 samples each, and 471, 470 and 462 m/s with ±16, 8 and 4.
int samples(const WaveScales& s, double at_reference, int at_least) {
  return std::max(at_least, static_cast<int>(std::lround(at_reference * s.samples_per_reference())));
}

TrackerConfig common(const WaveScales& s) {
  TrackerConfig t;
  t.expected_speed_m_per_s = s.c0_m_per_s;
  t.max_front_speed_m_per_s = 1.2 * s.c0_m_per_s;
  t.causal_speed_m_per_s = 1.2 * s.c0_m_per_s;
  t.causal_origin_height_m = s.outlet_width_m;
  t.causal_origin_time_s = s.opening_time_s;
  t.min_amplitude_m_per_s = 1e-4 * s.grain_speed_m_per_s;
  t.detrend_half_window_samples = samples(s, 16, 3);
  t.mean_time_constant_samples = samples(s, 100, 16);
  t.max_lag_samples = std::min(1024, samples(s, 128, 32));
  t.flow_mask_speed_m_per_s = 0.05 * s.grain_speed_m_per_s;
  t.remove_block_mean = true;
  t.track_global_field = true;
  return t;
}
}  // namespace

WaveScales wave_scales(const Derived& d, double outlet_width_m) {
  WaveScales s;
  s.c0_m_per_s = d.c0_m_per_s;
  s.grain_speed_m_per_s = d.grain_speed_m_per_s;
  s.outlet_width_m = outlet_width_m;
  return s;
}

TrackerConfig static_front_config(const WaveScales& s) {
  TrackerConfig t = common(s);
  t.region = FieldRegion::Static;
  t.min_front_speed_m_per_s = 0.1 * s.c0_m_per_s;  // slower: the flowing zone's rising edge, not a front
  t.flow_mask_margin_bins = 4;
  t.flow_mask_hold_samples = samples(s, 32, 4);
  t.min_span_bins = 8;  // a front followed over fewer than 8 bins is a fragment (e.g. a fast front leaving the column's top)
  return t;
}

TrackerConfig flow_wave_config(const WaveScales& s) {
  TrackerConfig t = common(s);
  t.region = FieldRegion::Flowing;
  t.min_front_speed_m_per_s = 0.1 * s.c0_m_per_s;
  t.flow_mask_margin_bins = 2;                      // eroded: the zone's edge stays out
  t.speed_needs_fronts = false;
  // A trace in the speckle is a front only when it is long and clean: 20 detections at 5 scales over 30
  // bins with a speed of 5 standard errors. With the static defaults (6 detections at 4 scales over 4
  // bins) the default scene's flowing zone gave 139 "fronts" at 30–240 m/s around a global 84 m/s,
  // most of them on no trace a person sees; with 12 over 15 bins, 55; with these, 17 at 73–129 m/s.
  // Even these are not all on the dominant traces (several cross them more steeply), which is why the
  // flow waves' speed comes from the whole-field estimators and not from the fronts (docs/analysis.md).
  t.threshold = 5;
  t.min_points = 20;
  t.min_span_bins = 30;
  t.min_speed_significance = 5;
  // The traces a person reads (the dark bands, seconds long) persist over the whole column; inside
  // them finer structure runs faster and fades within tens of bins. The lag ℓ(Δ) between heights
  // shows it: on the paper scene at E = 1e5 about 1.4 samples per bin at Δ = 8–16 and 1.9 at Δ = 32
  // (113 against 83 m/s), and at Δ = 1 a zero lag (neighbouring bins move together). So the slant
  // stack's lines span 96 bins and the lag chain starts at 4 bins: with 48 and 1 the two estimators
  // disagreed on 3 of 14 replicas (default scene and paper scene, 10 s), with these they agree on all
  // (docs/analysis.md).
  t.stack_bins = 96;
  t.min_lag_separation_bins = 4;
  t.beam_frequency = true;
  return t;
}

}  // namespace silo::analysis
