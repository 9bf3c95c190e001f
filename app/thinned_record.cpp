#include "app/thinned_record.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace silo::app {

ThinnedRecord::ThinnedRecord(std::size_t n_heights, std::size_t n_fields, std::size_t max_columns)
    : nh_(n_heights), nf_(n_fields), max_columns_(max_columns < 2 ? 2 : max_columns), sum_(n_fields), n_(n_fields) {}

void ThinnedRecord::reach(std::size_t col) {
  while (col >= max_columns_) {  // the sample falls past the cap: halve the record first
    halve();
    col /= 2;
  }
  if (col < time_n_.size()) return;
  time_sum_.resize(col + 1, 0.0);
  time_n_.resize(col + 1, 0);
  for (std::size_t f = 0; f < nf_; ++f) {
    sum_[f].resize((col + 1) * nh_, 0.0);
    n_[f].resize((col + 1) * nh_, 0);
  }
}

void ThinnedRecord::halve() {
  // Stored column c becomes c / 2: sums and counts add, so a mean stays the mean of its samples.
  const std::size_t m = time_n_.size(), half = (m + 1) / 2;
  for (std::size_t c = 0; c < m; ++c) {
    const std::size_t to = c / 2;
    if (c == to) continue;
    time_sum_[to] = (c % 2 ? time_sum_[to] : 0.0) + time_sum_[c];
    time_n_[to] = (c % 2 ? time_n_[to] : 0) + time_n_[c];
    for (std::size_t f = 0; f < nf_; ++f)
      for (std::size_t j = 0; j < nh_; ++j) {
        sum_[f][to * nh_ + j] = (c % 2 ? sum_[f][to * nh_ + j] : 0.0) + sum_[f][c * nh_ + j];
        n_[f][to * nh_ + j] = (c % 2 ? n_[f][to * nh_ + j] : 0) + n_[f][c * nh_ + j];
      }
  }
  time_sum_.resize(half);
  time_n_.resize(half);
  for (std::size_t f = 0; f < nf_; ++f) {
    sum_[f].resize(half * nh_);
    n_[f].resize(half * nh_);
  }
  stride_ *= 2;
}

void ThinnedRecord::add_time(std::size_t k, double time_s) {
  reach(k / stride_);
  const std::size_t c = k / stride_;
  time_sum_[c] += time_s;
  ++time_n_[c];
}

void ThinnedRecord::add_row(std::size_t k, std::size_t field, const std::vector<double>& values) {
  if (field >= nf_ || values.size() != nh_) throw std::invalid_argument("ThinnedRecord::add_row: wrong field or row size");
  const std::size_t c = k / stride_;
  if (c >= time_n_.size()) throw std::invalid_argument("ThinnedRecord::add_row: a row before its sample's time");
  for (std::size_t j = 0; j < nh_; ++j)
    if (std::isfinite(values[j])) sum_[field][c * nh_ + j] += values[j], ++n_[field][c * nh_ + j];
}

std::vector<double> ThinnedRecord::times_s() const {
  std::vector<double> t(time_n_.size());
  for (std::size_t c = 0; c < t.size(); ++c) t[c] = time_n_[c] ? time_sum_[c] / time_n_[c] : std::numeric_limits<double>::quiet_NaN();
  return t;
}

std::vector<double> ThinnedRecord::field(std::size_t f) const {
  std::vector<double> v(sum_.at(f).size());
  for (std::size_t i = 0; i < v.size(); ++i)
    v[i] = n_[f][i] ? sum_[f][i] / n_[f][i] : std::numeric_limits<double>::quiet_NaN();
  return v;
}

}  // namespace silo::app
