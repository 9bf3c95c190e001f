// The opening front as LAMMPS-style studies pick it: the first arrival of a disturbance at each height,
// and a robust straight line through the arrivals.
//
// Per bin j at height h_j, before the outlet's reach can have arrived, t < t_reach,j = (h_j − D)/c_max
// (c_max = 1.2 c0), the residual r (vy minus its centred running median, global_field.h) is the packing's
// own noise: its level n_j = median |r| over those samples (bins with fewer than 8 such samples take the
// median of the others' levels). The first arrival is the first sample after t_reach,j with
//   |r_j| ≥ max(k n_j, a_min)          (k = 6, a_min the tracker's noise floor in m/s).
// The arrivals (t_j, h_j) are fitted by a Theil–Sen line (the median of the pairwise slopes of points at
// least 4 bins apart; intercept the median of h − c t); arrivals whose robust scatter about it exceeds
// 3 bins are not a front; points farther than 3 robust σ from it are dropped, and a least-squares line
// through the rest gives c ± its standard error. The speed is given only with ≥ 12 inliers spanning
// ≥ 20 bins and 0 < c ≤ c_max.
#pragma once
#include <cstddef>
#include <vector>

#include "analysis/wave_report.h"

namespace silo::analysis {

class FirstArrival {
 public:
  // Bin centres, the source height D, the opening time, c_max and the amplitude floor a_min (m/s).
  FirstArrival(std::vector<double> heights_m, double source_height_m, double opening_time_s, double max_speed_m_per_s,
               double min_amplitude_m_per_s);
  // Takes the residual column r at time t (NaN or 0 where empty).
  void add(double time_s, const std::vector<double>& residual_m_per_s);
  // The opening front's speed from the arrivals so far.
  Measured speed_m_per_s() const;
  // Heights (bins) with an arrival so far.
  std::size_t arrivals() const;

 private:
  std::vector<double> heights_m_;
  double source_m_, t_open_s_, c_max_, a_min_;
  std::vector<std::vector<double>> quiet_abs_;  // |r| per bin before its reach (at most 256 kept)
  std::vector<double> arrival_s_;               // NaN until it arrives
};

}  // namespace silo::analysis
