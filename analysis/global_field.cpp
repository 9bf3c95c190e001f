#include "analysis/global_field.h"

#include <algorithm>

namespace silo::analysis {

GlobalField::GlobalField(std::size_t n_bins, const TrackerConfig& cfg)
    : n_bins_(n_bins),
      block_bins_(std::max(2, cfg.mean_block_bins)),
      warmup_(cfg.warmup_samples),
      remove_block_mean_(cfg.remove_block_mean),
      anomaly_(n_bins, cfg.mean_time_constant_samples, cfg.scale_floor_fraction),
      mask_(n_bins, cfg.flow_mask_speed_m_per_s, cfg.flow_mask_margin_bins, cfg.flow_mask_hold_samples, cfg.region) {
  if (cfg.detrend_half_window_samples > 0)
    baseline_ = std::make_unique<CentredBaseline>(n_bins, cfg.detrend_half_window_samples);
}

bool GlobalField::push(const std::vector<double>& vy, const std::vector<double>& a_tracker,
                       const std::vector<double>& z_tracker, std::vector<double>& z_out, std::vector<double>& w_out) {
  if (!baseline_) {
    mask_.update(vy, w_out);
    z_out.assign(z_tracker.begin(), z_tracker.end());
    out_a_.assign(a_tracker.begin(), a_tracker.end());
    out_vy_.assign(vy.begin(), vy.end());
  } else {
    if (!baseline_->push(vy, delayed_, base_, residual_)) return false;
    anomaly_.update(residual_, out_a_, z_out);
    if (++outputs_ <= warmup_) std::fill(z_out.begin(), z_out.end(), 0.0);
    mask_.update(base_, w_out);
  }
  // z_c = ω clamp(z, −8, 8).
  z_out.resize(n_bins_, 0.0);
  for (std::size_t j = 0; j < n_bins_; ++j) z_out[j] = w_out[j] * std::clamp(z_out[j], -8.0, 8.0);
  if (remove_block_mean_) remove_block_means(z_out, w_out);
  return true;
}

void GlobalField::remove_block_means(std::vector<double>& z, const std::vector<double>& w) const {
  for (std::size_t j0 = 0; j0 < n_bins_; j0 += block_bins_) {
    const std::size_t j1 = std::min(n_bins_, j0 + block_bins_);
    // z_j ← z_j − ω_j Σ z_i / Σ ω_i over the block.
    double sz = 0, sw = 0;
    for (std::size_t j = j0; j < j1; ++j) sz += z[j], sw += w[j];
    if (!(sw > 0)) continue;
    for (std::size_t j = j0; j < j1; ++j) z[j] -= w[j] * sz / sw;
  }
}

}  // namespace silo::analysis
