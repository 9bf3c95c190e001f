#include "analysis/baseline.h"

#include <algorithm>
#include <cmath>

namespace silo::analysis {

CentredBaseline::CentredBaseline(std::size_t n_bins, int half_window)
    : n_bins_(n_bins), half_(std::max(1, half_window)), ring_((2 * half_ + 1) * n_bins, std::nan("")) {}

bool CentredBaseline::push(const std::vector<double>& vy, std::vector<double>& delayed, std::vector<double>& baseline,
                           std::vector<double>& residual) {
  const std::int64_t len = 2 * half_ + 1;
  double* dst = &ring_[static_cast<std::size_t>(count_ % len) * n_bins_];
  for (std::size_t j = 0; j < n_bins_; ++j) dst[j] = j < vy.size() ? vy[j] : std::nan("");
  ++count_;
  if (count_ < len) return false;
  // The window is complete: its centre is column count_ − 1 − D.
  const double* centre = &ring_[static_cast<std::size_t>((count_ - 1 - half_) % len) * n_bins_];
  delayed.assign(centre, centre + n_bins_);
  baseline.assign(n_bins_, std::nan(""));
  residual.assign(n_bins_, std::nan(""));
  for (std::size_t j = 0; j < n_bins_; ++j) {
    if (!std::isfinite(centre[j])) continue;
    scratch_.clear();
    for (std::int64_t q = 0; q < len; ++q) {
      const double v = ring_[static_cast<std::size_t>(q) * n_bins_ + j];
      if (std::isfinite(v)) scratch_.push_back(v);
    }
    // b = median (the upper one of an even count: empty bins inside the window leave fewer values).
    const auto mid = scratch_.begin() + static_cast<std::ptrdiff_t>(scratch_.size() / 2);
    std::nth_element(scratch_.begin(), mid, scratch_.end());
    baseline[j] = *mid;
    residual[j] = centre[j] - *mid;
  }
  return true;
}

}  // namespace silo::analysis
