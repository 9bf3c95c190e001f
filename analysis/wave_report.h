// The results of the wave analysis, as plain structs (analysis/json.h serialises them).
// Every number that can be "unresolved" is a Measured: a value with its error, or resolved = false
// and a reason. Nothing is invented: an unresolved value is NaN.
#pragma once
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "analysis/flow_mask.h"

namespace silo::analysis {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A measured quantity with its standard error, or the reason it could not be measured.
struct Measured {
  double value = kNaN;         // NaN when unresolved
  double error = kNaN;         // one standard error (NaN when unknown or unresolved)
  bool resolved = false;       // true when value is a measurement
  std::string reason;          // why it is unresolved (empty when resolved)

  // A resolved value.
  static Measured of(double value, double error) { return {value, error, true, {}}; }
  // An unresolved value with its reason.
  static Measured unresolved(std::string why) { return {kNaN, kNaN, false, std::move(why)}; }
};

// One point of a front's trajectory.
struct FrontPoint {
  double time_s = 0;                 // sample time
  double height_m = 0;               // ridge height (sub-bin)
  double amplitude_m_per_s = 0;      // vy anomaly at the ridge (signed, m/s)
};

// A confirmed upward-travelling front (finished or still live).
struct Front {
  int id = 0;                        // stable id, in order of confirmation
  int polarity = 0;                  // +1: vy anomaly above the running mean, -1: below
  bool live = false;                 // still being tracked at the last column
  double birth_time_s = 0;           // first detection
  double birth_height_m = 0;         // fitted height at birth_time_s
  double death_time_s = 0;           // last detection (where it died out, or the latest sample if live)
  double death_height_m = 0;         // fitted height at death_time_s
  double speed_m_per_s = 0;          // least-squares slope dh/dt
  double speed_err_m_per_s = kNaN;   // its standard error
  int n_points = 0;                  // detections on the track
  double amplitude_m_per_s = 0;      // largest |vy anomaly| along the track
  double birth_amplitude_m_per_s = 0;  // mean |anomaly| of the first few detections
  double death_amplitude_m_per_s = 0;  // mean |anomaly| of the last few detections
  // Attenuation length L in |A|(h) ∝ exp(−(h − h_birth)/L), from a fit of ln|A| against height;
  // NaN unless the amplitude decays by more than two standard errors of the fitted slope.
  double attenuation_length_m = kNaN;
  std::vector<FrontPoint> trajectory;  // detections (decimated to at most TrackerConfig::max_trajectory_points)

  // Fitted height at time t.
  double height_at(double t_s) const { return birth_height_m + speed_m_per_s * (t_s - birth_time_s); }
};

// A live front as render/ draws it.
struct LiveFront {
  int id = 0;                        // same id as in Front
  int polarity = 0;                  // +1 / -1
  double current_height_m = 0;       // fitted height at the latest sample time
  double speed_m_per_s = 0;          // current speed estimate
  double speed_err_m_per_s = kNaN;   // its error
  double birth_time_s = 0;           // first detection
  double birth_height_m = 0;         // fitted height at birth
  double last_time_s = 0;            // last detection
};

// Everything the wave analysis measures from a spacetime field.
struct WaveReport {
  // Which wave this is: "flow" (the paper's waves, in the flowing column) or "static_front" (the opening
  // front and the traces in the static packing above the flowing zone); TrackerConfig::region.
  std::string kind = "flow";
  // Input description.
  std::int64_t n_columns = 0;              // columns seen
  double sample_interval_s = kNaN;         // median interval between columns
  double bin_height_m = kNaN;              // spacing of the height bins
  double max_trackable_speed_m_per_s = kNaN;  // fastest speed the tracker can follow (max bins per sample)
  // Fronts.
  int n_fronts = 0;                        // confirmed fronts of the dominant polarity
  int n_fronts_positive = 0;               // confirmed fronts with a positive anomaly
  int n_fronts_negative = 0;               // confirmed fronts with a negative anomaly
  int dominant_polarity = 0;               // polarity used for frequency and wavelength (0 if none)
  std::vector<Front> fronts;               // every confirmed front (both polarities), by id
  Measured front_speed_m_per_s;            // weighted mean of the fronts' own speeds
  // Global speed from the whole field.
  Measured slant_stack_speed_m_per_s;      // estimator 1: slant stack (Radon) peak
  Measured lag_speed_m_per_s;              // estimator 2: cross-correlation lag between heights
  Measured speed_m_per_s;                  // the run's wave speed (inverse-variance mean of the two)
  bool estimators_agree = false;           // |c1 − c2| ≤ 2 sqrt(σ1² + σ2²) (false if either is unresolved)
  Measured first_arrival_speed_m_per_s;    // static front only: the opening front from first arrivals (first_arrival.h)
  std::int64_t first_arrival_heights = 0;  // heights the opening front reached
  double speed_over_c0 = kNaN;             // c / c0 with c0 = TrackerConfig::expected_speed_m_per_s (NaN if either is unknown)
  // Frequency and wavelength.
  double reference_height_m = kNaN;        // height at which front passages are counted
  Measured passage_frequency_hz;           // fronts per second passing the reference height (flow: bands per second in the beams, wave_beam.h)
  Measured spectral_frequency_hz;          // peak of the anomaly's power spectrum (flow: of the beams)
  int beam_reference_heights = 0;          // flow: beams the two frequency estimators read
  Measured frequency_hz;                   // the run's frequency (passage if resolved, else spectral)
  Measured wavelength_m;                   // λ = c / f with propagated error
  Measured spacing_wavelength_m;           // mean height spacing of coexisting consecutive fronts
  // Diagnostics.
  std::int64_t n_detections = 0;           // ridge detections (all, before linking)
  std::int64_t n_orphan_strong_detections = 0;  // strong ridges that never joined a confirmed front
  std::vector<std::string> notes;          // human-readable remarks (why something is unresolved, etc.)
};

// The two kinds of wave of a run, each measured in its own region (run_wave_config.h).
struct RunWaves {
  WaveReport flow;                         // the paper's c, f, λ: traces inside the moving column
  WaveReport static_front;                 // the opening front and the static-packing traces above it
};

// Tunable parameters of the tracker (the defaults suit fields normalised per bin; see docs/analysis.md).
struct TrackerConfig {
  // Anomaly: vy minus its running mean per bin (exponential, time constant in samples), divided by
  // a robust running scale (running median of |anomaly| / 0.6745).
  double mean_time_constant_samples = 100;
  double scale_floor_fraction = 0.05;      // scale ≥ this × the plain running rms
  int warmup_samples = 8;                  // no detections before this many columns
  // Ridge detection in one column.
  double threshold = 4.0;                  // minimum prominence in scales
  double strong_threshold = 6.0;           // "strong" ridge (used to diagnose coarse sampling)
  int prominence_bins = 6;                 // half-window for the prominence bases
  int suppression_bins = 3;                // keep only the highest ridge within ±this many bins
  int smooth_bins = 1;                     // box smoothing half-width in height before detection (0 = none)
  // Linking detections into tracks.
  double max_bins_per_sample = 6;          // fastest front followed (bins advanced between two samples)
  double gate_bins = 1.5;                  // tolerance around the predicted height
  int max_missed_samples = 5;              // a track dies after this many columns without a detection
  // Confirming a track as a front.
  int min_points = 6;                      // detections
  double min_span_bins = 4;                // height travelled
  double min_speed_significance = 3;       // speed / error
  // Slower tracks are not fronts, and the global estimators search only faster speeds (0 = off).
  // Set it (e.g. to a fraction of c0) when slow upward features such as the rising edge of the flowing
  // zone would otherwise be taken for fronts.
  double min_front_speed_m_per_s = 0;
  std::size_t max_trajectory_points = 512; // trajectory kept per front (decimated beyond)
  std::size_t max_fronts_listed = 200;     // WaveReport::fronts keeps the most significant (most detections) beyond this
  // Global estimators.
  int stack_bins = 48;                     // height extent of one slant-stack line (bins)
  int mean_block_bins = 48;                // height of a block whose simultaneous mean remove_block_mean subtracts
  double min_bins_per_sample = 0.05;       // slowest speed searched by the global estimators
  double speed_grid_ratio = 1.02;          // ratio between neighbouring trial speeds
  int max_lag_samples = 128;               // longest lag of the cross-correlation
  int min_lag_separation_bins = 1;         // smallest height separation the lag estimator correlates (then ×2 up to 32)
  int height_groups = 4;                   // height groups for the lag estimator's error
  int fft_size = 1024;                     // Welch segment length (samples) of the spectrum
  // What the global estimators read (global_field.h). The defaults read the tracker's own anomaly
  // (synthetic fields); analysis/run_wave_config.h switches all of this on for real runs, where the flowing zone's
  // speckle, its slowly rising edge and the whole packing ringing at once swamp the fronts.
  int detrend_half_window_samples = 0;     // D of the centred running-median baseline (0 = off)
  double flow_mask_speed_m_per_s = 0;      // bins with baseline vy below −this are masked (0 = off)
  int flow_mask_margin_bins = 2;           // masked bins are widened by this many bins up and down
  int flow_mask_hold_samples = 32;         // a bin stays masked this many columns after it stops flowing
  bool remove_block_mean = false;          // subtract each stack block's mean (the simultaneous part)
  // Find the fronts in that same field instead of the tracker's own anomaly (live fronts then lag by
  // detrend_half_window_samples columns).
  bool track_global_field = false;
  // Which region those read: the static packing (the opening front and its traces) or the flowing
  // column (the paper's flow waves); flow_mask.h.
  FieldRegion region = FieldRegion::Static;
  // What can exist (0 = off). A front faster than max_front_speed_m_per_s is not a pressure front (c0 is
  // the solid's own sound speed; granular fronts are slower), and the global estimators search no
  // faster. A front born above causal_origin_height_m + causal_speed_m_per_s · (t − causal_origin_time_s)
  // lies where no disturbance from the outlet can have reached: settle ringing or noise, not a front.
  double max_front_speed_m_per_s = 0;
  double causal_speed_m_per_s = 0;
  double causal_origin_height_m = 0;       // the outlet's own size (the source region)
  double causal_origin_time_s = 0;         // the opening
  // The noise level a detection must stand out from: |anomaly| ≥ this (m/s) as well as the threshold in
  // scales (0 = off). A field that is smooth in time has a detrended residual of exactly zero and a robust
  // scale of ~0; any wiggle there would otherwise be a many-sigma "ridge".
  double min_amplitude_m_per_s = 0;
  // The global estimators report only once a front is confirmed (off for the flowing column, where the
  // waves are traces in speckle that the slant stack and the lag correlation see but no single track follows).
  bool speed_needs_fronts = true;
  // Frequency.
  int min_fronts_for_frequency = 3;
  // Measure the frequency on beams of raw vy stacked along the measured speed (wave_beam.h) instead of
  // from the fronts' passages and the anomaly's Welch spectrum; both beam estimators must then agree.
  // On for the flowing column (run_wave_config.h), whose fronts one by one are speckle.
  bool beam_frequency = false;        // passages needed for a passage frequency
  // Optional hint, e.g. the scene's c0 = sqrt(E/ρ): only used to warn when it exceeds the trackable speed.
  double expected_speed_m_per_s = kNaN;
};

}  // namespace silo::analysis
