// The field the global estimators (slant stack, lag correlation, spectrum) read, one column at a time.
//
// Off (TrackerConfig::detrend_half_window_samples = 0, the default): the tracker's own normalised
// anomaly, z_c = ω clamp(z, −8, 8), with ω = 0 only in empty bins (and in the flowing zone when
// flow_mask_speed_m_per_s > 0, judged on vy itself).
// On (for real runs; analysis/run_wave_config.h): per bin
//   b = centred running median of vy over 2D + 1 columns (baseline.h),  r = vy − b,
//   z = r / s  (s the robust running scale of r, anomaly.h),
//   ω = 0 in the flowing zone b < −v_flow, widened and held (flow_mask.h), else 1,
//   z_c = ω clamp(z, −8, 8),
// and, with remove_block_mean, per block of mean_block_bins bins from the bottom the mean over its analysed bins
//   z_c,j ← z_c,j − ω_j Σ_{i ∈ block} z_c,i / Σ_{i ∈ block} ω_i,
// which removes what moves the whole block at once (the packing ringing as a whole after the flow
// stops or starts: an infinite apparent speed that every steep line of the slant stack picks up).
// A travelling front of width w changes a block's mean by only ~w/B of its amplitude.
// The columns come out delayed by D (delay()); the clipping at ±8 keeps single outliers from dominating.
#pragma once
#include <cstddef>
#include <memory>
#include <vector>

#include "analysis/anomaly.h"
#include "analysis/baseline.h"
#include "analysis/flow_mask.h"
#include "analysis/wave_report.h"

namespace silo::analysis {

// Builds the global estimators' columns (z_c, ω) from the vy columns and the tracker's anomaly.
class GlobalField {
 public:
  GlobalField(std::size_t n_bins, const TrackerConfig& config);
  // Takes vy and the tracker's anomaly a and normalised anomaly z of the same column; true when an output column is
  // ready (z_c in z_out, ω in weight_out), which is the column delay() columns back.
  bool push(const std::vector<double>& vy_m_per_s, const std::vector<double>& a_tracker_m_per_s,
            const std::vector<double>& z_tracker, std::vector<double>& z_out,
            std::vector<double>& weight_out);
  // The anomaly r (m/s) of the latest output column (the tracker's a when detrending is off).
  const std::vector<double>& residual_m_per_s() const { return out_a_; }
  // The raw vy of the latest output column (delayed with it).
  const std::vector<double>& vy_m_per_s() const { return baseline_ ? delayed_ : out_vy_; }
  // Columns of delay (0 when detrending is off).
  int delay() const { return baseline_ ? baseline_->delay() : 0; }

 private:
  void remove_block_means(std::vector<double>& z, const std::vector<double>& w) const;
  std::size_t n_bins_;
  int block_bins_, warmup_;
  bool remove_block_mean_;
  std::unique_ptr<CentredBaseline> baseline_;  // null when off
  AnomalyFilter anomaly_;
  FlowMask mask_;
  std::vector<double> delayed_, base_, residual_, out_a_, out_vy_;
  long long outputs_ = 0;
};

}  // namespace silo::analysis
