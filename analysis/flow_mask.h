// Which height bins the global estimators read: the flowing zone near the outlet is masked out.
//
// The pressure fronts travel through the nearly static packing above the flowing zone. Inside the
// flowing zone vy is large and downward, its anomaly is speckle that saturates the normalised field,
// and its rising edge and the whole-column accelerations are slow or simultaneous features that
// every trial slope picks up; they swamp the fronts in the slant stack and pull the lag correlation
// to the wrong speed (docs/analysis.md). A bin is flowing when its slowly varying baseline
// (baseline.h, the centred running median of vy, which a passing front does not move) is
//   b_j < −v_flow;
// the mask is widened by `margin_bins` on each side in height and held for `hold_samples` columns
// after the bin stops flowing (the flow stops abruptly and the whole column rings for a while).
// Empty bins (NaN) are always masked. Weights are 1 (analysed) or 0 (masked); with v_flow ≤ 0 only
// empty bins are masked.
//
// The flow waves (the paper's c, f, λ) are the opposite region: FieldRegion::Flowing keeps only the bins
// that flow now (b_j < −v_flow) and lie more than `margin_bins` inside the flowing zone (eroded, so the
// zone's rising edge, a slow step in vy, stays out), and masks everything else; there is no hold.
#pragma once
#include <cstddef>
#include <vector>

namespace silo::analysis {

// Which part of the column an analysis reads.
enum class FieldRegion {
  Static,   // everything but the flowing zone (widened and held): the static packing above it
  Flowing,  // only the flowing zone's interior (eroded)
};

// Per-bin 0/1 weights of the global estimators, updated column by column (causal).
class FlowMask {
 public:
  // n_bins bins; flow_speed_m_per_s = v_flow (≤ 0: mask only empty bins).
  FlowMask(std::size_t n_bins, double flow_speed_m_per_s, int margin_bins, int hold_samples,
           FieldRegion region = FieldRegion::Static);
  // Takes the next baseline column (m/s, NaN = empty) and fills weight (1 = analysed, 0 = masked).
  void update(const std::vector<double>& baseline_m_per_s, std::vector<double>& weight);

 private:
  double flow_m_per_s_;
  int margin_, hold_;
  FieldRegion region_;
  std::vector<int> since_flowing_;  // columns since the bin was last flowing (large = never)
  std::vector<char> flowing_;
};

}  // namespace silo::analysis
