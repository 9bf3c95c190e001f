// The flow waves' frequency from beams: the vy field stacked along the waves' own speed (issue 11).
//
// The paper's waves are the dark-blue bands of Fig. 2: pulses of the flow, tenths of a second to
// seconds long, in which the grains run down faster, rising at c. The detrended anomaly the speed
// estimators read (vy minus its median over ±16 samples) keeps only the pulses' sharp edges and the
// speckle, and fronts tracked one by one in it count speckle: their passage rate came out at 10–40 Hz
// where a person counts one band every 1–3 s. So the frequency is measured on raw vy instead, stacked
// along the measured speed c:
//
//   b_r(t) = Σ_j ω vy (t + (h_j − h_r)/c, h_j) / Σ_j ω (t + (h_j − h_r)/c, h_j),   |j − j_r| ≤ H,
//
// with linear interpolation in time, ω the flowing region's 0/1 mask (flow_mask.h), H = 24 bins (a
// tenth of the flowing column where that is shorter, at least 8), and b_r defined
// where at least half the line lies in the flowing region. A wave moving at c adds up along the line;
// speckle, uncorrelated along it, averages away (a velocity filter). The reference heights h_r are
// spaced 2H + 1 bins apart, so their beams share no bin. Two estimators read the beams:
//
//   passages: each beam box-smoothed over `smoothing_s`, its slow trend (a centred box mean over T/3:
//     the column speeding up as the flowing zone grows) removed; its minima (the bands: vy most
//     negative) whose prominence is at least `prominence_fraction` × (P95 − P5), and 6 times the
//     smoothed beam's noise (from the raw beam's 1- and 2-sample differences), are passages; a height
//     with ≥ 3 passages gives f_r = (n − 1)/(t_last − t_first) ± f_r cv/sqrt(n − 1) (cv of its intervals).
//     f = median f_r over heights; the heights see the same bands, so σ_f = max(1.2533 std(f_r)/sqrt(n_r),
//     median σ_r) ⊕ f·τ/(t_last − t_first) (the timing of a passage ~ the smoothing τ).
//   autocorrelation (the power spectrum's Fourier transform, Wiener–Khinchin): of each smoothed beam's
//     rate of change (the bands' sharp edges; the slow trend has none), normalised by the number of
//     defined pairs at each lag; per height τ* = its first maximum after the first negative value that
//     reaches 0.15, if that stands 2.5 standard errors of speckle out (Bartlett) and lies within T/2 (two
//     periods); f = median 1/τ* over heights, once two of them have one and they agree (median
//     absolute deviation ≤ 30 % of f: a train repeats together up the column, speckle at random lags),
//     σ_f from their scatter ⊕ one lag step.
//     Tried (24 Dec) and not kept: pooling the heights' autocorrelations (one pool, a jackknife over
//     heights), with this filter or with the rate of change smoothed by a Gaussian of 0.05 s. It
//     removed speckle's single-height repeats (32 of 40 seeds at 5 ms resolved the autocorrelation
//     alone here; the passages keep the combined frequency from them) and resolved four slow bands
//     in 10 s at 0.02 s, but on silo's paper scene at E = 1e7 the period drifts with height (0.94 s at
//     100 m to 1.14 s at 300 m on the LAMMPS record) and the pool blurred the ~1 s repeat below 0.15:
//     3.0 s against the passages' 1.15 Hz, refused, in both replicas; at E = 1e4 it gained nothing on
//     silo's replicas (1 of 3, as here).
// The frequency is reported only when both resolve and agree (combine_frequencies). A periodogram needs ≥ 3 periods in the record to put its peak
//     away from the red background; at E = 1e4–1e5 a 10 s drain holds 3–4 (f ≈ 0.35–0.4 Hz), so it
//     could not resolve them.
//
// Memory: the history holds every column's vy (float) and ω (byte) for the whole run, decimated in time
// by 2 (pairs averaged) whenever it would exceed `max_values`: 700 bins × 16,667 columns (paper scene at
// E = 1e7, 10 s) is 11.7 million values, 58 MB.
#pragma once
#include <cstdint>
#include <vector>

#include "analysis/wave_report.h"

namespace silo::analysis {

// What the beam estimators measure.
struct BeamFrequency {
  Measured passages_hz;          // pulse passages at the reference heights
  Measured autocorrelation_hz;   // first repeat of the beams' mean autocorrelation
  int reference_heights = 0;     // beams long enough to read (≥ 30 % of the record defined)
  double record_s = 0;           // the record's length
};

// Parameters of the beams and their two estimators.
struct BeamParams {
  int half_width_bins = 24;            // H: the beam spans 2H + 1 bins (a tenth of the flowing column if shorter, ≥ 8)
  double smoothing_s = 0.05;           // box smoothing of a beam before its minima are found
  double prominence_fraction = 0.3;    // a passage's prominence, in units of the beam's P95 − P5
  double noise_prominence = 6;         // … and in units of the smoothed beam's noise
  std::size_t max_values = std::size_t{1} << 24;  // history cap (values) before decimating in time
};

// The whole run's raw vy and flowing-region mask, and the beams read from it.
class BeamHistory {
 public:
  BeamHistory(std::size_t n_bins, BeamParams params = {});
  // Takes one column (raw vy, NaN where empty; ω in {0, 1}) at a uniform sample interval.
  void add(const std::vector<double>& vy_m_per_s, const std::vector<double>& weight);
  // Both estimators for waves at `speed_bins_per_sample` (in bins per original sample), with the
  // original sample interval dt_s.
  BeamFrequency measure(double speed_bins_per_sample, double dt_s) const;
  // Columns stored (after decimation) and the decimation factor.
  std::size_t columns() const { return columns_; }
  int stride() const { return stride_; }

 private:
  void decimate();
  std::vector<double> beam(std::size_t j_ref, double shift_per_bin, int half_width_bins) const;
  std::size_t n_bins_;
  BeamParams p_;
  std::vector<float> vy_;            // columns × bins (0 where ω = 0)
  std::vector<std::uint8_t> w_;      // columns × bins
  std::size_t columns_ = 0;
  int stride_ = 1;                   // original samples per stored column
  std::vector<double> acc_vy_, acc_w_;  // the partial column being averaged (stride > 1)
  int acc_n_ = 0;
};

// The flow waves' frequency from the two beam estimators: where both resolve and agree,
// |f1 − f2| ≤ 2 sqrt(σ1² + σ2²), their inverse-variance mean with half their difference added to the
// error (as for the speed); otherwise unresolved, saying which resolved and why the other did not.
Measured combine_frequencies(const Measured& passages, const Measured& autocorrelation);

}  // namespace silo::analysis
