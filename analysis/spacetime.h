// Spacetime diagrams: one Column per sample time, binned in height.
//
// A SpacetimeSampler lives in the simulation thread. Every sample interval it bins the particles by
// height: per bin the mean vertical velocity of the particles whose centre lies in it, and the volume
// fraction φ = (volume of the sphere parts between the bin's two y-planes) / (width × bin height × depth).
// Sums are accumulated in 64-bit fixed point, so a column does not depend on the memory order of the
// particles or on how the work is split (the engine may re-sort its arrays at any time).
// Memory stays bounded: the sampler keeps the last `window_columns` columns for the live panel and a
// queue of columns not yet handed to the store (take_new_columns()), itself capped.
#pragma once
#include <cstddef>
#include <cstdint>
#include <deque>
#include <span>
#include <vector>

namespace silo::sim {
struct Snapshot;
}

namespace silo::analysis {

// One spacetime column: the state of every height bin at one sample time.
struct Column {
  double time_s = 0.0;                  // sample time
  std::vector<double> vy_m_per_s;       // mean vertical velocity per bin; NaN where the bin is empty
  std::vector<double> phi;              // volume fraction per bin (0 where empty)
  std::vector<std::int32_t> count;      // particles with their centre in the bin
};

// A whole spacetime field as stored in run.h5: rows are sample times, columns are height bins.
struct SpacetimeField {
  std::vector<double> time_s;           // sample times, increasing, (nominally) uniform
  std::vector<double> height_m;         // bin centres, increasing, uniform
  std::vector<double> vy_m_per_s;       // [time × height] row-major; NaN = no data
  std::vector<double> phi;              // [time × height] row-major, or empty if not stored

  // Number of sample times (rows).
  std::size_t n_times() const { return time_s.size(); }
  // Number of height bins (columns).
  std::size_t n_heights() const { return height_m.size(); }
  // vy at sample k, bin j.
  double vy(std::size_t k, std::size_t j) const { return vy_m_per_s[k * n_heights() + j]; }
  // Row k as a Column (count left empty, phi empty if not stored).
  Column column(std::size_t k) const;
  // Appends a column (its vy and phi must have n_heights() entries; phi may be empty if the field has none).
  void append(const Column& c);
  // Builds a field from bin centres and a list of columns.
  static SpacetimeField from_columns(std::vector<double> height_m, const std::vector<Column>& columns);
};

// The field averaged over blocks of k consecutive samples (a trailing partial block is dropped): per
// bin the mean of the finite values (NaN if none), the block's mean time; phi likewise when stored.
// For files sampled much finer than the analysis needs (a 1 ms LAMMPS record at E = 1e4).
SpacetimeField average_in_time(const SpacetimeField& field, std::size_t k);

// Largest sample interval at which a front moving at speed_m_per_s (e.g. c0 = sqrt(E/ρ)) advances no
// more than max_bins_per_sample bins between samples, rounded down to a whole number of time steps
// (at least one step). E.g. c0 = 316 m/s, bin 1 m, 2 bins -> 6.3e-3 s; c0 = 3162 m/s -> 6.3e-4 s.
double recommended_sample_interval_s(double speed_m_per_s, double bin_height_m, double dt_s,
                                     double max_bins_per_sample = 2.0);

// Bins particle states into spacetime columns (runs in the simulation thread; not thread-safe).
class SpacetimeSampler {
 public:
  // A silo of the given height is cut into bins of bin_height_m from y = 0 upward (the last bin may
  // reach above height_m); width and depth give the bin volume for φ.
  SpacetimeSampler(double height_m, double bin_height_m, double width_m, double depth_m,
                   std::size_t window_columns = 4096, std::size_t max_pending_columns = 1 << 16);

  // The fraction of the box's width that is open in each bin (1 = all of it; a hopper's wedge takes
  // the rest): φ is divided by it, so that it is the volume fraction of the open part. One value per
  // bin; not called = 1 everywhere.
  void set_open_width_fractions(std::vector<double> fraction_per_bin);

  // Bins one state. The spans (same length, any memory order) hold centre heights (m), vertical
  // velocities (m/s) and radii (m). Particles whose centre lies outside [0, n_bins*bin) count for no
  // bin's velocity; their sphere parts inside the bins still count for φ.
  void sample(double time_s, std::span<const double> y_m, std::span<const double> vy_m_per_s,
              std::span<const double> radius_m);
  // Convenience: bins a snapshot (its y, vy, radius).
  void sample(const sim::Snapshot& snap);

  // The columns sampled since the last call (oldest first); the store writes them.
  std::vector<Column> take_new_columns();
  // The most recent columns kept in memory (oldest first), at most window_columns of them.
  const std::deque<Column>& window() const { return window_; }
  // The window as a field (for the live spacetime panel or a tracker restart).
  SpacetimeField window_field() const;
  // Bin centres, m.
  const std::vector<double>& heights_m() const { return heights_m_; }
  // Number of height bins.
  std::size_t n_bins() const { return heights_m_.size(); }
  // Bin height, m.
  double bin_height_m() const { return bin_height_m_; }
  // Columns dropped because take_new_columns() was not called often enough (should stay 0).
  std::uint64_t dropped_columns() const { return dropped_; }
  // Columns sampled so far.
  std::uint64_t sampled_columns() const { return sampled_; }

 private:
  double bin_height_m_, bin_volume_m3_;
  std::vector<double> open_fraction_;  // per bin, empty = 1
  std::vector<double> heights_m_;
  std::size_t window_columns_, max_pending_;
  std::deque<Column> window_;
  std::vector<Column> pending_;
  std::uint64_t dropped_ = 0, sampled_ = 0;
  // Scratch accumulators (kept to avoid allocation per sample).
  std::vector<std::int64_t> vy_fixed_, vol_fixed_;
  std::vector<std::int32_t> count_;
};

}  // namespace silo::analysis
