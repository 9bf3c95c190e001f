#include "app/spacetime_history.h"

#include <algorithm>
#include <cmath>

namespace silo::app {

SpacetimeHistory::SpacetimeHistory(std::vector<double> heights_m, std::size_t max_columns)
    : heights_(std::move(heights_m)), record_(heights_.size(), 1, max_columns < 4 ? 4 : max_columns) {}

void SpacetimeHistory::add(const analysis::Column& c) {
  record_.add_time(samples_, c.time_s);
  if (c.vy_m_per_s.size() == heights_.size()) {
    record_.add_row(samples_, 0, c.vy_m_per_s);
  } else {  // padded with NaN or cut to the heights
    std::vector<double> vy(c.vy_m_per_s.begin(),
                           c.vy_m_per_s.begin() + static_cast<std::ptrdiff_t>(std::min(c.vy_m_per_s.size(), heights_.size())));
    vy.resize(heights_.size(), std::nan(""));
    record_.add_row(samples_, 0, vy);
  }
  ++samples_;
}

}  // namespace silo::app
