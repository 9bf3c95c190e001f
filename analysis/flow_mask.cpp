#include "analysis/flow_mask.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace silo::analysis {

FlowMask::FlowMask(std::size_t n_bins, double flow_speed_m_per_s, int margin_bins, int hold_samples, FieldRegion region)
    : flow_m_per_s_(flow_speed_m_per_s),
      margin_(std::max(0, margin_bins)),
      hold_(std::max(0, hold_samples)),
      region_(region),
      since_flowing_(n_bins, std::numeric_limits<int>::max() / 2),
      flowing_(n_bins, 0) {}

void FlowMask::update(const std::vector<double>& baseline, std::vector<double>& weight) {
  const int nb = static_cast<int>(flowing_.size());
  weight.assign(nb, 1.0);
  const bool masking = flow_m_per_s_ > 0;
  for (int j = 0; j < nb; ++j) {
    const double b = j < static_cast<int>(baseline.size()) ? baseline[j] : std::nan("");
    if (!std::isfinite(b)) {
      weight[j] = 0.0;
      flowing_[j] = 0;
      continue;
    }
    // Flowing now: b_j < −v_flow; still masked for hold_samples columns afterwards.
    const bool now = masking && b < -flow_m_per_s_;
    since_flowing_[j] = now ? 0 : std::min(since_flowing_[j], std::numeric_limits<int>::max() / 2) + 1;
    flowing_[j] = since_flowing_[j] <= hold_ ? 1 : 0;
  }
  if (region_ == FieldRegion::Flowing) {
    // Only the bins flowing now, farther than margin_bins from any bin that does not flow (or is empty).
    std::vector<char> flowing_now(nb, 0);
    for (int j = 0; j < nb; ++j) flowing_now[j] = masking && weight[j] > 0 && since_flowing_[j] == 0;
    for (int j = 0; j < nb; ++j) {
      bool inside = flowing_now[j];
      for (int i = std::max(0, j - margin_); inside && i <= std::min(nb - 1, j + margin_); ++i) inside = flowing_now[i];
      weight[j] = inside ? 1.0 : 0.0;
    }
    return;
  }
  if (!masking) return;
  // Widen in height: a bin within margin_bins of a flowing bin is masked too.
  for (int j = 0; j < nb; ++j) {
    if (!flowing_[j]) continue;
    for (int i = std::max(0, j - margin_); i <= std::min(nb - 1, j + margin_); ++i) weight[i] = 0.0;
  }
}

}  // namespace silo::analysis
