// A ring buffer of the most recent normalised-anomaly columns, addressed by absolute column index.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace silo::analysis {

// Fixed-capacity history of equally long columns (the global estimators read from it).
class ColumnRing {
 public:
  // Holds the last `capacity` columns of n_bins values each.
  ColumnRing(std::size_t capacity, std::size_t n_bins)
      : capacity_(capacity), n_bins_(n_bins), data_(capacity * n_bins, 0.0) {}
  // Appends a column (n_bins values); it gets index size() − 1.
  void push(const std::vector<double>& column) {
    double* dst = &data_[(count_ % capacity_) * n_bins_];
    for (std::size_t j = 0; j < n_bins_; ++j) dst[j] = j < column.size() ? column[j] : 0.0;
    ++count_;
  }
  // Value of bin j in column k (k must be one of the last capacity() columns).
  double at(std::int64_t k, std::size_t j) const { return data_[(static_cast<std::size_t>(k) % capacity_) * n_bins_ + j]; }
  // Pointer to column k's values.
  const double* column(std::int64_t k) const { return &data_[(static_cast<std::size_t>(k) % capacity_) * n_bins_]; }
  // Columns pushed so far.
  std::int64_t size() const { return static_cast<std::int64_t>(count_); }
  // Capacity in columns.
  std::size_t capacity() const { return capacity_; }
  // Bins per column.
  std::size_t n_bins() const { return n_bins_; }

 private:
  std::size_t capacity_, n_bins_;
  std::vector<double> data_;
  std::size_t count_ = 0;
};

}  // namespace silo::analysis
