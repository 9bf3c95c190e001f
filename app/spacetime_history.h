// SpacetimeHistory: the spacetime columns of a whole run, kept for the live panel and the
// end-of-run image with bounded memory: past `max_columns` the oldest half is thinned by two
// (pairs of columns averaged), so long runs keep their whole time span at a coarser step.
// (The store keeps every column at full resolution.)
#pragma once
#include <cstddef>
#include <vector>

#include "analysis/spacetime.h"

namespace silo::app {

class SpacetimeHistory {
 public:
  explicit SpacetimeHistory(std::vector<double> heights_m, std::size_t max_columns = 4096);
  void add(const analysis::Column& c);
  const std::vector<double>& times_s() const { return times_; }
  const std::vector<double>& heights_m() const { return heights_; }
  const std::vector<double>& vy_m_per_s() const { return vy_; }   // [time x height]
  std::size_t columns() const { return times_.size(); }

 private:
  std::vector<double> heights_, times_, vy_;
  std::size_t max_columns_;
  std::size_t thinned_up_to_ = 0;   // columns [0, thinned_up_to_) are already averaged pairs
  void thin();
};

}  // namespace silo::app
