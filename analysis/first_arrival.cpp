#include "analysis/first_arrival.h"

#include <algorithm>
#include <cmath>

#include "analysis/peak.h"

namespace silo::analysis {

namespace {
constexpr double kSigmas = 6.0;           // k: an arrival stands this many noise levels out
constexpr std::size_t kMinQuiet = 8;      // samples before the reach that make a bin's own noise level
constexpr std::size_t kMaxQuiet = 256;    // and at most this many are kept
constexpr int kMinInliers = 12;
constexpr double kMinSpanBins = 20;
constexpr double kMinPairBins = 4;
constexpr double kMaxScatterBins = 3;   // robust scatter of the arrivals about their line
}  // namespace

FirstArrival::FirstArrival(std::vector<double> heights_m, double source_height_m, double opening_time_s,
                           double max_speed_m_per_s, double min_amplitude_m_per_s)
    : heights_m_(std::move(heights_m)),
      source_m_(source_height_m),
      t_open_s_(opening_time_s),
      c_max_(max_speed_m_per_s),
      a_min_(min_amplitude_m_per_s),
      quiet_abs_(heights_m_.size()),
      arrival_s_(heights_m_.size(), kNaN) {}

void FirstArrival::add(double t, const std::vector<double>& r) {
  const std::size_t nb = std::min(heights_m_.size(), r.size());
  // Noise levels: each bin's own, else the median of the others'.
  std::vector<double> level(nb, kNaN), known;
  for (std::size_t j = 0; j < nb; ++j)
    if (quiet_abs_[j].size() >= kMinQuiet) known.push_back(level[j] = median_of(quiet_abs_[j]));
  const double fallback = known.empty() ? kNaN : median_of(known);
  for (std::size_t j = 0; j < nb; ++j) {
    if (!std::isfinite(r[j])) continue;
    const double reach_s = t_open_s_ + (heights_m_[j] - source_m_) / c_max_;
    if (t < reach_s) {
      if (quiet_abs_[j].size() < kMaxQuiet) quiet_abs_[j].push_back(std::abs(r[j]));
      continue;
    }
    if (std::isfinite(arrival_s_[j])) continue;
    const double n = std::isfinite(level[j]) ? level[j] : fallback;
    if (!std::isfinite(n)) continue;  // no noise level yet anywhere: cannot tell an arrival
    if (std::abs(r[j]) >= std::max(kSigmas * n, a_min_)) arrival_s_[j] = t;
  }
}

std::size_t FirstArrival::arrivals() const {
  return static_cast<std::size_t>(std::count_if(arrival_s_.begin(), arrival_s_.end(), [](double t) { return std::isfinite(t); }));
}

Measured FirstArrival::speed_m_per_s() const {
  std::vector<double> ts, hs;
  for (std::size_t j = 0; j < arrival_s_.size(); ++j)
    if (std::isfinite(arrival_s_[j])) ts.push_back(arrival_s_[j]), hs.push_back(heights_m_[j]);
  const double bin = heights_m_.size() >= 2 ? (heights_m_.back() - heights_m_.front()) / (heights_m_.size() - 1) : 1.0;
  if (static_cast<int>(ts.size()) < kMinInliers)
    return Measured::unresolved("first arrival: " + std::to_string(ts.size()) + " heights reached, " +
                                std::to_string(kMinInliers) + " needed");
  // Theil–Sen: c = median of (h_b − h_a)/(t_b − t_a) over pairs at least kMinPairBins apart.
  std::vector<double> slopes;
  for (std::size_t a = 0; a < ts.size(); ++a)
    for (std::size_t b = a + 1; b < ts.size(); ++b)
      if (std::abs(hs[b] - hs[a]) >= kMinPairBins * bin && ts[b] != ts[a]) slopes.push_back((hs[b] - hs[a]) / (ts[b] - ts[a]));
  if (slopes.empty()) return Measured::unresolved("first arrival: the arrivals are simultaneous");
  const double c_ts = median_of(slopes);
  std::vector<double> icpt(ts.size()), res(ts.size());
  for (std::size_t i = 0; i < ts.size(); ++i) icpt[i] = hs[i] - c_ts * ts[i];
  const double a_ts = median_of(icpt);
  for (std::size_t i = 0; i < ts.size(); ++i) res[i] = std::abs(hs[i] - a_ts - c_ts * ts[i]);
  const double sigma = std::max(1.4826 * median_of(res), bin);
  // Arrivals of a front lie on a line; scattered ones (noise crossing the threshold at random) do not.
  if (sigma > kMaxScatterBins * bin)
    return Measured::unresolved("first arrival: the arrivals do not lie on a line (robust scatter " +
                                std::to_string(sigma) + " m)");
  // Least squares through the inliers: h = a + c t.
  double n = 0, st = 0, sh = 0, stt = 0, sth = 0, hmin = 1e300, hmax = -1e300;
  for (std::size_t i = 0; i < ts.size(); ++i) {
    if (res[i] > 3 * sigma) continue;
    n += 1, st += ts[i], sh += hs[i], stt += ts[i] * ts[i], sth += ts[i] * hs[i];
    hmin = std::min(hmin, hs[i]), hmax = std::max(hmax, hs[i]);
  }
  const double dtt = stt - st * st / std::max(n, 1.0);
  if (n < kMinInliers || hmax - hmin < kMinSpanBins * bin || !(dtt > 0))
    return Measured::unresolved("first arrival: fewer than " + std::to_string(kMinInliers) + " arrivals on one line over " +
                                std::to_string(static_cast<int>(kMinSpanBins)) + " bins");
  const double c = (sth - st * sh / n) / dtt, a = (sh - c * st) / n;
  double ss = 0;
  for (std::size_t i = 0; i < ts.size(); ++i)
    if (res[i] <= 3 * sigma) ss += (hs[i] - a - c * ts[i]) * (hs[i] - a - c * ts[i]);
  const double err = std::sqrt(ss / std::max(1.0, n - 2) / dtt);
  if (!(c > 0) || c > c_max_) return Measured::unresolved("first arrival: the arrivals do not rise at 0 < c ≤ 1.2 c0");
  return Measured::of(c, err);
}

}  // namespace silo::analysis
