// WaveTracker: finds the upward-travelling fronts of a spacetime field as its columns arrive, and
// measures the run's wave speed, frequency and wavelength from the whole field seen so far.
//
// Per column: the normalised anomaly (anomaly.h) → ridges of each polarity (ridges.h) → linked into
// tracks and confirmed fronts (track_linker.h); the normalised column also feeds, through a bounded
// ring of recent columns, the slant stack (slant_stack.h), the lag correlation (lag_correlation.h)
// and the Welch spectrum (welch_spectrum.h); what those read is built by global_field.h (on real runs:
// detrended, outside the flowing zone, delayed by a few columns; the 0/1 mask rides in a second ring). Memory is bounded by the ring (a few thousand columns)
// plus the confirmed fronts. Everything is causal and deterministic, so analyze_spacetime() on a
// stored field gives exactly what the live tracker reported after its last column.
//
// The sample interval is taken as the median of the intervals seen (the first 4096); the global
// estimators assume nominally uniform sampling.
#pragma once
#include <deque>
#include <memory>
#include <span>
#include <vector>

#include "analysis/anomaly.h"
#include "analysis/column_ring.h"
#include "analysis/first_arrival.h"
#include "analysis/global_field.h"
#include "analysis/lag_correlation.h"
#include "analysis/slant_stack.h"
#include "analysis/spacetime.h"
#include "analysis/track_linker.h"
#include "analysis/wave_beam.h"
#include "analysis/wave_report.h"
#include "analysis/welch_spectrum.h"

namespace silo::analysis {

// Incremental front tracker and wave measurements (not thread-safe: one thread feeds and asks).
class WaveTracker {
 public:
  // Bin centres (increasing, uniform, at least 8 bins) and parameters.
  explicit WaveTracker(std::vector<double> heights_m, TrackerConfig config = {});
  // Takes the next column (its vy must have one value per bin; NaN = empty bin).
  void add_column(const Column& column);
  // Same, from a time and a vy row.
  void add_column(double time_s, std::span<const double> vy_m_per_s);
  // The confirmed fronts still being tracked, with their current heights.
  std::vector<LiveFront> live_fronts() const;
  // Every wave number from the columns so far (cheap enough to call once per frame).
  WaveReport report() const;
  // Bin centres.
  const std::vector<double>& heights_m() const { return heights_m_; }
  // Columns taken so far.
  std::int64_t columns() const { return columns_; }

 private:
  double sample_interval() const;
  void track(double time_s, const std::vector<double>& z, const std::vector<double>& a);
  // The report's passage, spectral and combined frequency: from beams (TrackerConfig::beam_frequency)
  // or from the dominant fronts and the anomaly's Welch spectrum.
  void frequency_from_beams(WaveReport& r) const;
  void frequency_from_fronts(WaveReport& r, const std::vector<const Front*>& dom, bool global_ok,
                             const std::string& no_front_reason) const;
  TrackerConfig cfg_;
  std::vector<double> heights_m_;
  double bin_m_;
  AnomalyFilter anomaly_;
  TrackLinker linker_;
  std::unique_ptr<SlantStack> stack_;
  std::unique_ptr<LagCorrelation> lag_;
  std::unique_ptr<WelchSpectrum> spectrum_;
  std::unique_ptr<ColumnRing> ring_, weight_ring_;
  std::unique_ptr<FirstArrival> first_arrival_;  // the static region's opening front (null elsewhere)
  std::unique_ptr<BeamHistory> beam_;            // the flowing column's raw vy for the beam frequency (null elsewhere)
  GlobalField global_;
  std::vector<double> a_, z_, vy_, zc_, weight_;
  std::vector<double> intervals_;
  double last_time_ = 0;
  std::deque<double> pending_times_;   // times of the columns the global field still holds back
  std::int64_t columns_ = 0, tracked_columns_ = 0, detections_ = 0;
};

// Feeds every row of the field through a WaveTracker and returns its report (what `silo analyze` calls).
// A field with fewer than 8 bins or a vy of the wrong size gives a report with everything unresolved.
WaveReport analyze_spacetime(const SpacetimeField& field, const TrackerConfig& config = {});

}  // namespace silo::analysis
