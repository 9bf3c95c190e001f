// Global speed estimator 2: the time lag of the cross-correlation between heights.
//
// For height separations Δ ∈ {1, 2, 4, 8, 16, 32} bins (from min_separation: {4, 8, 16, 32} for the flow
// waves, whose neighbouring bins move together at zero lag) and lags ℓ ∈ [−2, L] samples it accumulates
//   C_g(Δ, ℓ) = Σ_t Σ_{j ∈ group g} z(t, j) z(t + ℓ, j + Δ)      (and the number of products of two
// analysed bins, Σ ω(t, j) ω(t + ℓ, j + Δ), where ω is the 0/1 flow mask and a masked z is 0),
// column by column, for a few height groups g. A front rising at u bins per sample correlates bins Δ
// apart at the lag ℓ = Δ/u. The lag is found at the smallest separation first (the earliest local
// maximum reaching half the highest correlation, which is unambiguous against the period of a train),
// then followed to larger separations by predicting ℓ from the line so far and searching within ±40 %
// of the prediction; the slope of ℓ against Δ (least squares ℓ = ℓ0 + Δ/u: the running mean reshapes a
// slow pulse and shifts every lag by about the same ℓ0) gives 1/u. Run on the sum of the
// groups it gives the speed; run on each group separately, the scatter of the groups' speeds over
// sqrt(their number) gives the error (with a floor from the fit residuals and the lag resolution).
#pragma once
#include <cstdint>
#include <vector>

#include "analysis/column_ring.h"
#include "analysis/wave_report.h"

namespace silo::analysis {

// Incremental lag correlation over a ColumnRing.
class LagCorrelation {
 public:
  // n_bins heights split into `groups` groups; lags up to max_lag samples; separations from
  // min_separation bins, doubling up to 32.
  LagCorrelation(std::size_t n_bins, int groups, int max_lag, int min_separation = 1);
  // Columns of history it reads back.
  std::size_t history_needed() const { return static_cast<std::size_t>(max_lag_) + 3; }
  // Accumulates the products that the newest column of ring completes; weight holds the 0/1 masks
  // (flow_mask.h), and only pairs of analysed bins are counted.
  void add(const ColumnRing& ring, const ColumnRing& weight);
  // Speed in bins per sample (unresolved if no significant upward lag is found, or if it is slower
  // than u_floor).
  Measured estimate_bins_per_sample(double u_floor = 0, double u_ceiling = 1e300) const;

 private:
  struct Fit {
    bool ok = false;
    double samples_per_bin = 0, err = 0;
  };
  Fit fit(const std::vector<std::vector<double>>& c, const std::vector<std::vector<double>>& n) const;
  static constexpr int kNeg = 2;          // negative lags kept (for the parabola at ℓ = 0)
  std::vector<int> deltas_;
  std::vector<int> group_lo_, group_hi_;  // bin range [lo, hi) of each group
  int max_lag_;
  std::size_t n_bins_;
  // [group][delta][lag + kNeg]
  std::vector<std::vector<std::vector<double>>> c_, n_;
};

}  // namespace silo::analysis
