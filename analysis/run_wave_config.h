// The wave analysis of a real run, built from the scene's derived quantities (derived.h).
//
// A run carries two kinds of wave, each measured in its own region of the column (PHYSICS.md, "What to
// expect when you look"):
//  - flow waves, the paper's c, f and λ: upward traces inside the moving column, where the grains fall
//    fast. Read in the flowing zone's interior (FieldRegion::Flowing) of vy minus its centred running
//    median, normalised per bin; the slant stack and the lag correlation see them, while single tracks
//    rarely follow them through the speckle, so the global estimators do not wait for a confirmed front;
//  - the opening front and the static-packing traces above the flowing zone (FieldRegion::Static), as
//    before: the zone's rising edge (a slow step, 40–115 m/s) is kept out by the minimum speed 0.1 c0.
// Both share what can exist: no front faster than 1.2 c0 (c0 = sqrt(E/ρ) is the solid's own sound
// speed), none born where no disturbance from the outlet can have reached (above D + 1.2 c0 t), and no
// detection below a noise floor in m/s (a field smooth in time detrends to exactly zero, and its robust
// scale with it).
#pragma once
#include "analysis/derived.h"
#include "analysis/wave_report.h"

namespace silo::analysis {

// The scales of one run the configurations are built from.
struct WaveScales {
  double c0_m_per_s = kNaN;            // sqrt(E/ρ)
  double grain_speed_m_per_s = kNaN;   // v_G = sqrt(2 G d)
  double outlet_width_m = kNaN;        // D: the source region of the outlet's disturbances
  double opening_time_s = 0;           // when the plug was removed (t = 0 in silo's own fields)
  // The field's sample interval and the interval the windows below are stated for: silo's own rule
  // (recommended_sample_interval_s: a front at c0 advances 2 bins per sample). The filters' windows
  // are times, so a field sampled at another interval gets windows of as many samples as keep their
  // length in seconds (NaN: the field is sampled at the reference).
  double sample_interval_s = kNaN;
  double reference_interval_s = kNaN;
  // reference / sample interval (1 when either is unknown).
  double samples_per_reference() const {
    return sample_interval_s > 0 && reference_interval_s > 0 ? reference_interval_s / sample_interval_s : 1.0;
  }
};

// The scales of a scene.
WaveScales wave_scales(const Derived& d, double outlet_width_m);

// The static packing above the flowing zone: the opening front and its traces.
TrackerConfig static_front_config(const WaveScales& s);

// The flowing column: the paper's waves.
TrackerConfig flow_wave_config(const WaveScales& s);

}  // namespace silo::analysis
