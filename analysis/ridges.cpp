#include "analysis/ridges.h"

#include <algorithm>
#include <cmath>

namespace silo::analysis {

std::vector<Ridge> detect_ridges(const std::vector<double>& z, const std::vector<double>& anomaly,
                                 int polarity, double height0_m, double bin_m, const RidgeParams& p) {
  const int nb = static_cast<int>(z.size());
  std::vector<Ridge> out;
  if (nb < 3) return out;
  // w_j = p · Σ_{|i−j|≤s} z_i / sqrt(2s+1)   (edges: the sum over the bins that exist, same scaling).
  const int s = std::max(0, p.smooth_bins);
  const double norm = 1.0 / std::sqrt(2.0 * s + 1.0);
  std::vector<double> w(nb);
  for (int j = 0; j < nb; ++j) {
    double sum = 0;
    for (int i = std::max(0, j - s); i <= std::min(nb - 1, j + s); ++i) sum += z[i];
    w[j] = polarity * sum * norm;
  }
  std::vector<Ridge> candidates;
  const int P = std::max(1, p.prominence_bins);
  for (int j = 0; j < nb; ++j) {
    const double wj = w[j];
    if (wj < p.threshold) continue;  // prominence ≤ w_j − min ≤ ... cheap pre-filter: w_j must itself be high
    if (j > 0 && w[j - 1] > wj) continue;
    if (j + 1 < nb && w[j + 1] >= wj) continue;
    // prominence = w_j − max(base_below, base_above); a missing side does not constrain.
    double base = -1e300;
    if (j > 0) {
      double m = 1e300;
      for (int i = std::max(0, j - P); i < j; ++i) m = std::min(m, w[i]);
      base = std::max(base, m);
    }
    if (j + 1 < nb) {
      double m = 1e300;
      for (int i = j + 1; i <= std::min(nb - 1, j + P); ++i) m = std::min(m, w[i]);
      base = std::max(base, m);
    }
    const double prominence = wj - base;
    if (prominence < p.threshold) continue;
    if (std::abs(anomaly[j]) < p.min_amplitude_m_per_s) continue;  // below the bin's noise floor in m/s
    // Parabola through (j−1, j, j+1): offset δ = ½ (w₋ − w₊) / (w₋ − 2w₀ + w₊), |δ| ≤ ½.
    double delta = 0;
    if (j > 0 && j + 1 < nb) {
      const double den = w[j - 1] - 2 * wj + w[j + 1];
      if (den < 0) delta = std::clamp(0.5 * (w[j - 1] - w[j + 1]) / den, -0.5, 0.5);
    }
    candidates.push_back({height0_m + (j + delta) * bin_m, j, prominence, anomaly[j]});
  }
  // Non-maximum suppression: strongest first, drop any within ±suppression bins of a kept one.
  std::vector<int> order(candidates.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return candidates[a].prominence > candidates[b].prominence; });
  for (int idx : order) {
    const Ridge& c = candidates[idx];
    bool near = false;
    for (const Ridge& k : out) near = near || std::abs(k.bin - c.bin) <= p.suppression_bins;
    if (!near) out.push_back(c);
  }
  std::sort(out.begin(), out.end(), [](const Ridge& a, const Ridge& b) { return a.bin < b.bin; });
  return out;
}

}  // namespace silo::analysis
