#include "app/spacetime_history.h"

#include <cmath>

namespace silo::app {

SpacetimeHistory::SpacetimeHistory(std::vector<double> heights_m, std::size_t max_columns)
    : heights_(std::move(heights_m)), max_columns_(max_columns < 4 ? 4 : max_columns) {}

void SpacetimeHistory::add(const analysis::Column& c) {
  times_.push_back(c.time_s);
  vy_.insert(vy_.end(), c.vy_m_per_s.begin(), c.vy_m_per_s.end());
  vy_.resize(times_.size() * heights_.size(), std::nan(""));
  if (times_.size() > max_columns_) thin();
}

// Average consecutive pairs of the older half: t = (t_a + t_b)/2, vy = mean of the finite values.
void SpacetimeHistory::thin() {
  const std::size_t nh = heights_.size(), half = times_.size() / 2 & ~std::size_t{1};
  std::vector<double> t, v;
  for (std::size_t k = 0; k + 1 < half; k += 2) {
    t.push_back(0.5 * (times_[k] + times_[k + 1]));
    for (std::size_t j = 0; j < nh; ++j) {
      const double a = vy_[k * nh + j], b = vy_[(k + 1) * nh + j];
      v.push_back(std::isfinite(a) && std::isfinite(b) ? 0.5 * (a + b) : (std::isfinite(a) ? a : b));
    }
  }
  t.insert(t.end(), times_.begin() + static_cast<std::ptrdiff_t>(half), times_.end());
  v.insert(v.end(), vy_.begin() + static_cast<std::ptrdiff_t>(half * nh), vy_.end());
  times_.swap(t);
  vy_.swap(v);
}

}  // namespace silo::app
