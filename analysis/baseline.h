// A slowly varying baseline per height bin: the centred running median of vy over 2D + 1 columns.
//
//   b_j(k) = median{ vy_j(k − D), …, vy_j(k + D) }   (finite values only),   r_j(k) = vy_j(k) − b_j(k).
// A median follows a linear ramp exactly (the rising flowing zone decelerates the packing above it
// slowly; a causal running mean lags a ramp and leaves a long one-signed anomaly) and ignores a pulse
// shorter than D columns (a front passing the bin). Being centred, column k is ready when column k + D
// arrives: the output is delayed by D columns, the same delay for live and stored fields.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace silo::analysis {

// Delay line of 2D + 1 columns with a per-bin median.
class CentredBaseline {
 public:
  // n_bins bins, half window D ≥ 1 columns.
  CentredBaseline(std::size_t n_bins, int half_window);
  // Takes the next vy column. Once D columns later have arrived (true), fills the delayed column's
  // vy, its baseline b and residual r (NaN where the delayed bin is empty).
  bool push(const std::vector<double>& vy_m_per_s, std::vector<double>& delayed_vy_m_per_s,
            std::vector<double>& baseline_m_per_s, std::vector<double>& residual_m_per_s);
  // Columns of delay.
  int delay() const { return half_; }

 private:
  std::size_t n_bins_;
  int half_;
  std::vector<double> ring_;  // (2D + 1) × n_bins, column k at (k mod (2D + 1))
  std::int64_t count_ = 0;
  std::vector<double> scratch_;
};

}  // namespace silo::analysis
