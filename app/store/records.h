// Plain records the store reads and writes besides sim::Snapshot and sim::Checkpoint.
// They belong to the store, not to analysis/: the app maps analysis results into them, so the store
// does not depend on analysis/ and `silo analyze` can read files written by anyone.
#pragma once
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "app/store/attribute.h"

namespace silo::store {

/// The spacetime diagram: vy (and optionally phi) sampled at times x heights.
struct SpacetimeData {
  std::vector<double> time_s;      ///< [T] sample times
  std::vector<double> height_m;    ///< [H] bin centres
  std::vector<double> vy_m_per_s;  ///< [T x H] row-major: vy_m_per_s[t * H + h]
  std::vector<double> phi;         ///< [T x H] row-major volume fraction, or empty if the file has none
  /// Non-empty if the file was damaged (a writer killed inside a flush) and only the readable first
  /// rows are returned; says how many rows of how many.
  std::string warning;

  std::size_t times() const { return time_s.size(); }      ///< T
  std::size_t heights() const { return height_m.size(); }  ///< H
  /// vy at time row t and height column h.
  double vy(std::size_t t, std::size_t h) const { return vy_m_per_s[t * heights() + h]; }
};

/// Particles that left through the outlet, in the order they were appended.
struct ExitRecords {
  std::vector<std::int32_t> tag;   ///< particle tag
  std::vector<double> time_s;      ///< exit time
  std::vector<std::int64_t> count; ///< cumulative number of exits up to and including this one (1, 2, ...)
};

/// One tracked wave front (a row of /waves/fronts/*).
struct WaveFrontRecord {
  std::int64_t id = 0;                 ///< tracker's front id
  double birth_time_s = 0.0;           ///< where the front was first seen
  double birth_height_m = 0.0;
  double speed_m_per_s = 0.0;          ///< fitted upward speed
  double speed_err_m_per_s = 0.0;      ///< its standard error
  double end_time_s = 0.0;             ///< where it was last seen
  double end_height_m = 0.0;
  double amplitude_m_per_s = 0.0;      ///< largest |vy anomaly| along the track
  std::int64_t polarity = 0;           ///< +1 anomaly above the running mean, -1 below
  std::int64_t n_points = 0;           ///< detections on the track
  std::int64_t kind = 0;               ///< 0: a flow-wave front (/waves), 1: a static front (/waves_static)
  bool operator==(const WaveFrontRecord&) const = default;
};

/// Global wave statistics, stored as attributes of /waves (NaN = not measured).
struct WaveSummaryRecord {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  double speed_m_per_s = kNaN;
  double speed_err_m_per_s = kNaN;
  double frequency_hz = kNaN;
  double frequency_err_hz = kNaN;
  double wavelength_m = kNaN;
  double wavelength_err_m = kNaN;
  std::vector<Attribute> extra;  ///< anything else worth keeping (written as further /waves attributes)
};

/// What read_waves() returns.
struct WavesRecord {
  std::vector<WaveFrontRecord> fronts;
  WaveSummaryRecord summary;
};

/// One stored frame as listed by StoreReader::list_frames().
struct FrameInfo {
  std::int64_t index = 0;  ///< the number in /frames/<index>
  double time_s = 0.0;     ///< its time_s attribute
  std::int64_t particles = 0;
};

}  // namespace silo::store
