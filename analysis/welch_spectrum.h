// The power spectrum of the normalised anomaly (Welch's method), summed over heights.
//
// Every N/2 columns the last N columns of each bin are Hann-windowed and Fourier transformed
// (Eigen's FFT), and |X_k|² is added to S_k. The frequency is the highest peak above the lowest two
// frequency bins (which the running-mean high-pass suppresses); if a peak at 1/2, 1/3 or 1/4 of it is
// at least 0.3 of its power, the lowest such sub-harmonic is taken instead (a train of narrow pulses
// has harmonics of nearly equal power). The peak is refined with a parabola in ln S; its error is the
// half width at half maximum over sqrt(number of segments), with a floor of 0.05 frequency bins.
#pragma once
#include <cstdint>
#include <vector>

#include "analysis/column_ring.h"
#include "analysis/wave_report.h"

namespace silo::analysis {

// Incremental Welch spectrum over a ColumnRing.
class WelchSpectrum {
 public:
  // n_bins heights, segments of fft_size columns (a power of two is fastest).
  WelchSpectrum(std::size_t n_bins, int fft_size);
  // Columns of history it reads back.
  std::size_t history_needed() const { return static_cast<std::size_t>(n_); }
  // Adds a segment when the newest column completes one.
  void add(const ColumnRing& ring);
  // Peak frequency in cycles per sample (unresolved without a segment or a significant peak).
  Measured estimate_cycles_per_sample() const;
  // Segments summed so far.
  std::int64_t segments() const { return segments_; }
  // The summed power per frequency bin k (frequency k / N cycles per sample).
  const std::vector<double>& power() const { return power_; }

 private:
  int n_;
  std::size_t n_bins_;
  std::vector<double> window_, power_;
  std::int64_t segments_ = 0;
};

}  // namespace silo::analysis
