// Global speed estimator 1: the slant stack (a discrete Radon transform) of the normalised anomaly.
//
// Heights are cut into blocks of B bins. For each trial speed u (bins per sample, on a geometric grid)
// and each start column k0, the line through the block's bins j0 + m at the (fractional) columns
// k0 + m/u is summed with linear interpolation in time:
//   s = Σ_m z(k0 + m/u, j0 + m)      (w_m the interpolation weight of point m),
// and the excess energy s² − Σ_m [(1−w_m)² + w_m²] (s² minus its expectation for unit white noise, which
// depends on how the line falls between columns, counting only analysed points: a masked point is 0
// and adds no noise) is accumulated per block and speed. Dividing s by its
// noise level instead would boost the coherent part unequally and bias the peak towards (or away from)
// speeds at which the line meets whole columns (u = 1, 1/2, 2, …). A line is finished, and summed, once
// the column k0 + (B−1)/u has arrived, so the transform builds up column by column in bounded memory.
// The speed is the peak of the mean excess over all blocks (an interior maximum at least twice the
// curve's median), refined by a parabola in log u. For its error the same sums are also kept per
// height block and per time block (the lines starting in each run of 32 columns; when there would
// be more than 64 time blocks, neighbours are merged pairwise and the length doubles). The error is
// the scatter of the peaks of those blocks whose own peak is significant over sqrt(their number),
// taking the partition (height or time) with more such blocks, at least three; otherwise half the
// peak's half-width at half maximum (a conservative bound). A floor of a quarter grid step is added.
#pragma once
#include <cstdint>
#include <vector>

#include "analysis/column_ring.h"
#include "analysis/wave_report.h"

namespace silo::analysis {

// Incremental slant stack over a ColumnRing.
class SlantStack {
 public:
  // n_bins heights, lines B = block_bins long, speeds u in [u_min, u_max] bins/sample spaced by `ratio`.
  SlantStack(std::size_t n_bins, int block_bins, double u_min, double u_max, double ratio);
  // Columns of history the stack reads back.
  std::size_t history_needed() const { return max_len_ + 2; }
  // Accumulates the lines that the newest column of ring completes; weight holds each point's 0/1
  // mask (flow_mask.h), which sets the noise expectation of the line.
  void add(const ColumnRing& ring, const ColumnRing& weight);
  // Peak speed in bins per sample among trial speeds ≥ u_floor (unresolved if there is no interior,
  // significant peak).
  Measured estimate_bins_per_sample(double u_floor = 0, double u_ceiling = 1e300) const;
  // Trial speeds (bins/sample) and the mean excess energy at each (for plots and tests).
  const std::vector<double>& grid() const { return u_; }
  // Mean excess energy per line at each trial speed, summed over blocks.
  std::vector<double> excess() const;

 private:
  struct Peak {
    bool ok = false;
    double u = 0, hwhm_log = 0, height = 0, spread = 0;
  };
  Peak find_peak(const std::vector<double>& m, std::size_t first) const;  // over trial speeds [first, end)
  std::vector<double> u_;                 // trial speeds
  std::vector<int> len_;                  // ceil((B−1)/u) columns per line
  std::vector<int> block_j0_;             // first bin of each block
  int block_ = 0;
  std::size_t max_len_ = 0;
  std::vector<std::vector<double>> sum_;  // [block][speed] Σ (s² − noise)
  std::vector<std::int64_t> count_;       // [speed] lines summed per block
  std::vector<double> s_;                 // scratch: one line sum per block
  std::vector<double> var_;               // scratch: its noise expectation per block
  std::int64_t tblock_len_ = 32;          // start columns per time block
  std::vector<std::vector<double>> tsum_;          // [time block][speed] Σ over height blocks
  std::vector<std::vector<std::int64_t>> tcount_;  // [time block][speed] lines
};

}  // namespace silo::analysis
