// A [time × height] record of a few fields (vy, φ, the anomaly) that a run keeps for a file written at
// its end (spacetime.vti, app/vtk_output.h), in bounded memory: past `max_columns` columns, each pair of
// stored columns becomes their mean and the stride (original samples per stored column) doubles, so the
// record stays uniform in time and never exceeds max_columns (issue 15: a run of any length plateaus;
// the 1e6-step soak grew by 180 MB keeping every sample). A stored column is the mean of the finite
// values of its samples, NaN where none is; a field's row may arrive later than its column's time (the
// anomaly is delayed by its baseline). With stride 1 every value is kept exactly.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace silo::app {

class ThinnedRecord {
 public:
  ThinnedRecord(std::size_t n_heights, std::size_t n_fields, std::size_t max_columns = 4096);

  // The time of original sample k (k = 0, 1, … in order).
  void add_time(std::size_t k, double time_s);
  // Field `field`'s values at original sample k (n_heights of them; k already given a time).
  void add_row(std::size_t k, std::size_t field, const std::vector<double>& values);

  std::size_t stride() const { return stride_; }
  std::size_t columns() const { return time_n_.size(); }
  // The stored columns' times (means of their samples' times) and a field as [column × height] means.
  std::vector<double> times_s() const;
  std::vector<double> field(std::size_t f) const;
  // Bytes held per stored column (for the memory estimate): a double sum and a count per value.
  static double bytes_per_column(std::size_t n_heights, std::size_t n_fields) {
    return static_cast<double>(n_heights * n_fields) * (sizeof(double) + sizeof(std::uint32_t)) + 16.0;
  }

 private:
  void halve();                 // pairs of stored columns → one; stride × 2
  void reach(std::size_t col);  // stored columns up to col exist
  std::size_t nh_, nf_, max_columns_, stride_ = 1;
  std::vector<double> time_sum_;
  std::vector<std::uint32_t> time_n_;
  std::vector<std::vector<double>> sum_;          // per field, [column × height]
  std::vector<std::vector<std::uint32_t>> n_;     // per field, finite values summed
};

}  // namespace silo::app
