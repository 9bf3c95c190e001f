#include "analysis/welch_spectrum.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <unsupported/Eigen/FFT>

#include "analysis/peak.h"

namespace silo::analysis {

WelchSpectrum::WelchSpectrum(std::size_t n_bins, int fft_size) : n_(std::max(16, fft_size)), n_bins_(n_bins) {
  // Hann window w_m = ½ (1 − cos(2π m / N)).
  window_.resize(n_);
  for (int m = 0; m < n_; ++m) window_[m] = 0.5 * (1.0 - std::cos(2.0 * M_PI * m / n_));
  power_.assign(n_ / 2 + 1, 0.0);
}

void WelchSpectrum::add(const ColumnRing& ring) {
  const std::int64_t count = ring.size();
  if (count < n_ || (count - n_) % (n_ / 2) != 0) return;
  const std::int64_t first = count - n_;
  Eigen::FFT<double> fft;
  std::vector<double> x(n_);
  std::vector<std::complex<double>> spec;
  for (std::size_t j = 0; j < n_bins_; ++j) {
    bool any = false;
    for (int m = 0; m < n_; ++m) {
      x[m] = ring.at(first + m, j) * window_[m];
      any = any || x[m] != 0.0;
    }
    if (!any) continue;
    fft.fwd(spec, x);
    for (int k = 0; k <= n_ / 2; ++k) power_[k] += std::norm(spec[k]);
  }
  ++segments_;
}

Measured WelchSpectrum::estimate_cycles_per_sample() const {
  if (segments_ == 0) return Measured::unresolved("spectrum: the field is shorter than one FFT segment");
  const int kmax = n_ / 2 - 1;
  const int kmin = 2;
  if (kmax <= kmin + 1) return Measured::unresolved("spectrum: segment too short");
  int best = kmin;
  for (int k = kmin; k <= kmax; ++k)
    if (power_[k] > power_[best]) best = k;
  std::vector<double> band(power_.begin() + kmin, power_.begin() + kmax + 1);
  const double med = median_of(band);
  if (!(power_[best] > 5.0 * med)) return Measured::unresolved("spectrum: no peak stands out of the background");
  // Lowest sub-harmonic with at least 0.3 of the peak power.
  for (int m = 4; m >= 2; --m) {
    const int c = static_cast<int>(std::lround(static_cast<double>(best) / m));
    if (c < kmin + 1) continue;
    int loc = c;
    for (int k = std::max(kmin + 1, c - 1); k <= std::min(kmax - 1, c + 1); ++k)
      if (power_[k] > power_[loc]) loc = k;
    if (power_[loc] >= 0.3 * power_[best] && power_[loc] >= power_[loc - 1] && power_[loc] >= power_[loc + 1]) {
      best = loc;
      break;
    }
  }
  if (best <= kmin || best >= kmax) return Measured::unresolved("spectrum: peak at the edge of the resolvable band");
  const double delta = parabola_offset(std::log(power_[best - 1]), std::log(power_[best]), std::log(power_[best + 1]));
  const double k_peak = best + delta;
  // Half width at half maximum, interpolated on each side.
  const double half = 0.5 * power_[best];
  int i = best;
  while (i > kmin && power_[i - 1] > half) --i;
  const double left = (best - i) + (power_[i] - half) / std::max(1e-300, power_[i] - power_[i - 1]);
  i = best;
  while (i < kmax && power_[i + 1] > half) ++i;
  const double right = (i - best) + (power_[i] - half) / std::max(1e-300, power_[i] - power_[i + 1]);
  const double hwhm = 0.5 * (left + right);
  const double err_bins = std::hypot(hwhm / std::sqrt(static_cast<double>(segments_)), 0.05);
  return Measured::of(k_peak / n_, err_bins / n_);
}

}  // namespace silo::analysis
