// Links ridges of consecutive columns into upward-travelling tracks and confirms fronts.
//
// Each polarity is tracked separately. A track predicts its height at the new sample time from a
// least-squares line through its detections (running sums, so any length costs O(1)); a track with a
// single detection accepts anything from gate below its height up to max_bins_per_sample per elapsed
// sample above it. Tracks are served longest first, each taking the nearest free ridge inside its
// gate; ridges left over start new tracks. A track that misses more than max_missed columns ends.
// A track becomes a front once it has min_points detections, has risen min_span bins and its speed
// is positive and significant; unconfirmed tracks that end are dropped (their strong ridges are
// counted as "orphans", the sign of fronts moving too fast for the sampling).
#pragma once
#include <cstdint>
#include <vector>

#include "analysis/ridges.h"
#include "analysis/wave_report.h"

namespace silo::analysis {

// The tracks of one run; both polarities.
class TrackLinker {
 public:
  // Parameters from the tracker configuration; bin_m is the bin height.
  TrackLinker(const TrackerConfig& config, double bin_m);
  // Adds the ridges of one column at time t (ridges per polarity: index 0 for +1, 1 for −1).
  void add(double time_s, const std::vector<Ridge>& positive, const std::vector<Ridge>& negative);
  // Confirmed fronts: finished ones and the live confirmed tracks, ordered by id.
  std::vector<Front> fronts() const;
  // Live confirmed fronts at the latest time.
  std::vector<LiveFront> live_fronts() const;
  // Strong ridges (prominence ≥ strong_threshold) on tracks that ended unconfirmed.
  std::int64_t orphan_strong() const { return orphan_strong_; }

 private:
  // Running sums of (x, y) pairs for a least-squares line y = a + b x.
  struct LineSums {
    double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
    void add(double x, double y) {
      n += 1;
      sx += x;
      sy += y;
      sxx += x * x;
      sxy += x * y;
      syy += y * y;
    }
  };
  struct Track {
    int polarity = 0;
    int id = -1;                              // front id once confirmed, −1 before
    double t0 = 0;                            // time origin of the sums
    LineSums fit;                             // height against time (t relative to t0)
    LineSums atten;                           // ln|A| against height
    double last_t = 0, last_y = 0, first_t = 0;
    double max_amp = 0;
    std::vector<double> first_amps, last_amps;  // |A| of the first / last few detections
    int missed = 0;
    std::int64_t strong = 0;
    std::size_t stride = 1, since_kept = 0;   // trajectory decimation
    std::vector<FrontPoint> trajectory;
    // Slope and intercept of y = a + b (t − t0); false when fewer than two distinct times.
    bool line(double& a, double& b) const;
    double speed_error() const;
    void push(double t, const Ridge& r, double strong_threshold, std::size_t max_points);
  };
  Front to_front(const Track& tr, bool live) const;
  void step_polarity(double t, const std::vector<Ridge>& ridges, int polarity);
  bool confirmable(const Track& tr) const;
  bool too_fast(const Front& f) const;

  TrackerConfig cfg_;
  double bin_m_;
  double latest_t_ = 0;
  std::vector<Track> tracks_;
  std::vector<Front> finished_;
  int next_id_ = 0;
  std::int64_t orphan_strong_ = 0;
};

}  // namespace silo::analysis
