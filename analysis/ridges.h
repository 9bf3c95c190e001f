// Ridge detection in one normalised-anomaly column.
//
// A ridge of polarity p is a local maximum of w = p·z̃ along height, where z̃ is z box-smoothed over
// ±smooth bins and rescaled by sqrt(2·smooth+1) (so white noise keeps unit variance while a front a
// few bins wide gains). It is kept when its prominence, w_j − max(min of w over the `prominence` bins
// below, min over the bins above), reaches the threshold — an offset or slow trend of the whole column
// has no prominence — and when no stronger ridge lies within ±suppression bins. The height is refined
// by a parabola through the three samples around the maximum.
#pragma once
#include <vector>

namespace silo::analysis {

// One ridge in one column.
struct Ridge {
  double height_m = 0;           // refined height
  int bin = 0;                   // bin of the maximum
  double prominence = 0;         // in units of the noise scale
  double amplitude_m_per_s = 0;  // raw anomaly at the bin (signed)
};

// Parameters of detect_ridges.
struct RidgeParams {
  double threshold = 4.0;        // minimum prominence
  int prominence_bins = 6;       // half-window of the prominence bases
  int suppression_bins = 3;      // non-maximum suppression radius
  int smooth_bins = 1;           // box smoothing half-width (0 = none)
  double min_amplitude_m_per_s = 0;  // the raw anomaly at the ridge must reach this too (0 = off)
};

// Ridges of polarity (+1 or −1) in z (normalised anomaly); anomaly (m/s) gives the amplitudes.
// Bin centres are height0_m + j·bin_m.
std::vector<Ridge> detect_ridges(const std::vector<double>& z, const std::vector<double>& anomaly_m_per_s,
                                 int polarity, double height0_m, double bin_m, const RidgeParams& params);

}  // namespace silo::analysis
