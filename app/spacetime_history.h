// SpacetimeHistory: the spacetime columns of a whole run, kept for the live panel and the
// end-of-run image with bounded memory (a ThinnedRecord of one field): past `max_columns`, pairs of
// columns become their means and the stride doubles, so a long run keeps its whole time span, uniform
// in time, at a coarser step. (The store keeps every column at full resolution.)
// Until 24 Dec 2026 it averaged pairs in the older half only, again at every overflow, so the oldest
// columns merged exponentially and the first column's time drifted late: the 1e6-step soak's
// spacetime.png showed nothing before t = 325 s of its 419 s.
#pragma once
#include <cstddef>
#include <vector>

#include "analysis/spacetime.h"
#include "app/thinned_record.h"

namespace silo::app {

class SpacetimeHistory {
 public:
  explicit SpacetimeHistory(std::vector<double> heights_m, std::size_t max_columns = 4096);
  // One column (vy padded with NaN or cut to the heights).
  void add(const analysis::Column& c);
  std::vector<double> times_s() const { return record_.times_s(); }
  const std::vector<double>& heights_m() const { return heights_; }
  std::vector<double> vy_m_per_s() const { return record_.field(0); }  // [time x height]
  std::size_t columns() const { return record_.columns(); }
  std::size_t stride() const { return record_.stride(); }  // samples per stored column

 private:
  std::vector<double> heights_;
  ThinnedRecord record_;
  std::size_t samples_ = 0;
};

}  // namespace silo::app
