// The normalised anomaly of a spacetime column, computed causally as columns arrive.
//
// Waves are small against the mean flow, so the tracker looks at
//   a_j(t) = vy_j(t) − m_j(t−),      z_j(t) = a_j(t) / s_j(t−),
// where m_j is a robust running mean of bin j and s_j a robust running scale:
//  - m_j: for the first 16 samples the cumulative mean, then m += (1/τ) · clamp(a, −2 s, +2 s)
//    (an exponential mean of time constant τ samples whose innovations are clipped, Huber style, so
//    that strong fronts passing a large share of the time barely shift the baseline);
//  - s_j: a running median of |a| divided by 0.6745 (σ for Gaussian noise), tracked by multiplicative
//    steps q ← q (1 ± 1/(2τ)) as |a| lies above or below q (started from 0.845 × the mean |a| of the first
//    16 samples), floored at floor_fraction × the plain running rms of a (for a noiseless field).
// Empty bins (NaN) give z = 0 and do not update the statistics. Being causal, feeding columns one by
// one equals processing a field in batch.
#pragma once
#include <cstddef>
#include <vector>

namespace silo::analysis {

// Running per-bin mean and robust scale; turns vy columns into anomalies.
class AnomalyFilter {
 public:
  // n_bins height bins; see the file comment for the parameters.
  AnomalyFilter(std::size_t n_bins, double time_constant_samples, double floor_fraction);
  // Processes one column of vy (m/s, NaN = empty): fills anomaly_m_per_s (a, NaN-free: 0 where empty)
  // and normalised (z, 0 where empty or not yet warmed up).
  void update(const std::vector<double>& vy_m_per_s, std::vector<double>& anomaly_m_per_s,
              std::vector<double>& normalised);
  // Columns seen so far.
  std::size_t columns() const { return columns_; }

 private:
  double tau_, floor_fraction_;
  std::vector<double> mean_, mean_sq_, med_abs_;
  std::vector<std::size_t> n_;
  std::size_t columns_ = 0;
};

}  // namespace silo::analysis
