#include "analysis/anomaly.h"

#include <algorithm>
#include <cmath>

namespace silo::analysis {

namespace {
constexpr std::size_t kStartSamples = 16;       // anomalies averaged before the median tracker takes over
constexpr double kMedianOverMean = 0.845;       // median |a| / mean |a| for Gaussian a
constexpr double kSigmaOverMedian = 1.0 / 0.6745;  // σ / median |a| for Gaussian a
constexpr double kHuber = 2.0;                  // clip of the level's innovations, in scales
}  // namespace

AnomalyFilter::AnomalyFilter(std::size_t n_bins, double time_constant_samples, double floor_fraction)
    : tau_(std::max(1.0, time_constant_samples)),
      floor_fraction_(floor_fraction),
      mean_(n_bins, 0.0),
      mean_sq_(n_bins, 0.0),
      med_abs_(n_bins, 0.0),
      n_(n_bins, 0) {}

void AnomalyFilter::update(const std::vector<double>& vy, std::vector<double>& anomaly,
                           std::vector<double>& normalised) {
  const std::size_t nb = mean_.size();
  anomaly.assign(nb, 0.0);
  normalised.assign(nb, 0.0);
  ++columns_;
  for (std::size_t j = 0; j < std::min(nb, vy.size()); ++j) {
    const double v = vy[j];
    if (!std::isfinite(v)) continue;
    const std::size_t n = ++n_[j];
    if (n == 1) {
      mean_[j] = v;
      continue;
    }
    const std::size_t m = n - 1;  // anomalies seen, including this one
    const double a = v - mean_[j];
    // Scale from the statistics before this sample: s = max(median|a| / 0.6745, floor · rms).
    const double s = std::max(med_abs_[j] * kSigmaOverMedian, floor_fraction_ * std::sqrt(mean_sq_[j]));
    anomaly[j] = a;
    normalised[j] = (m > 2 && s > 0.0) ? a / s : 0.0;
    // Level: cumulative mean at first, then m += (1/τ) clamp(a, −1.5 s, 1.5 s).
    if (n <= kStartSamples || !(s > 0.0)) mean_[j] += a / static_cast<double>(n);
    else mean_[j] += std::clamp(a, -kHuber * s, kHuber * s) / tau_;
    // Mean square of the anomaly, same kind of average.
    mean_sq_[j] += std::max(1.0 / static_cast<double>(m), 1.0 / tau_) * (a * a - mean_sq_[j]);
    // Median of |a|: cumulative mean |a| × 0.845 at first, then multiplicative steps towards the median.
    const double aa = std::abs(a);
    if (m <= kStartSamples) {
      const double prev_mean = m > 1 ? med_abs_[j] / kMedianOverMean : 0.0;
      med_abs_[j] = kMedianOverMean * (prev_mean + (aa - prev_mean) / static_cast<double>(m));
    } else {
      const double step = 0.5 / tau_;  // the scale's memory is 4 τ
      med_abs_[j] *= aa > med_abs_[j] ? (1.0 + step) : (1.0 - step);
    }
  }
}

}  // namespace silo::analysis
