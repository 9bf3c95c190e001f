#include "app/accuracy/accuracy_metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace silo::app {
namespace {

std::string fmt_percent(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g%%", 100 * x);
  return b;
}

RelativeError unresolved(std::string why) { return {analysis::kNaN, false, std::move(why)}; }

}  // namespace

const AllowedError& allowed_error(Metric m) { return kAllowedErrors[static_cast<int>(m)]; }

analysis::Measured metric_value(const DrainMeasures& d, Metric m) {
  switch (m) {
    case Metric::DischargeRate:
      return d.discharge.valid ? analysis::Measured::of(d.discharge.rate_per_s, d.discharge.rate_err_per_s)
                               : analysis::Measured::unresolved(d.discharge.reason);
    case Metric::WaveSpeed: return d.waves.speed_m_per_s;
    case Metric::WaveFrequency: return d.waves.frequency_hz;
    case Metric::BulkPhi: return d.bulk_phi;
    case Metric::SpacetimeL2: break;
  }
  return analysis::Measured::unresolved("a comparison, not a value");
}

// e = |x_rung − x_ref| / |x_ref|
RelativeError relative_error(const analysis::Measured& rung, const analysis::Measured& ref) {
  if (!ref.resolved) return unresolved("unresolved in the reference: " + ref.reason);
  if (!rung.resolved) return unresolved("unresolved in the rung: " + rung.reason);
  if (ref.value == 0) return unresolved("the reference value is 0");
  RelativeError e{std::abs(rung.value - ref.value) / std::abs(ref.value), true, {}};
  // z = |x_rung − x_ref| / sqrt(σ_rung² + σ_ref²)
  const double sigma = std::sqrt(rung.error * rung.error + ref.error * ref.error);
  if (std::isfinite(sigma) && sigma > 0) e.z = std::abs(rung.value - ref.value) / sigma;
  else if (rung.value == ref.value) e.z = 0;
  return e;
}

std::size_t nearest_time_index(std::span<const double> times_s, double t_s) {
  const auto it = std::lower_bound(times_s.begin(), times_s.end(), t_s);
  if (it == times_s.begin()) return 0;
  if (it == times_s.end()) return times_s.size() - 1;
  const std::size_t hi = static_cast<std::size_t>(it - times_s.begin()), lo = hi - 1;
  return (t_s - times_s[lo] <= times_s[hi] - t_s) ? lo : hi;
}

// e = sqrt( Σ (vy_rung(t̃_k, h_j) − vy_ref(t_k, h_j))² / Σ vy_ref(t_k, h_j)² ), t̃_k nearest to t_k
RelativeError relative_l2(const analysis::SpacetimeField& rung, const analysis::SpacetimeField& ref) {
  if (ref.n_times() == 0 || rung.n_times() == 0) return unresolved("a field has no samples");
  if (rung.n_heights() != ref.n_heights()) return unresolved("the fields have different height bins");
  const std::size_t nh = ref.n_heights();
  // The rung's record covers [t_first − half an interval, t_last + half an interval] of its own samples.
  const double half = rung.n_times() > 1 ? 0.5 * (rung.time_s[1] - rung.time_s[0]) : 0.0;
  const double t_lo = rung.time_s.front() - half, t_hi = rung.time_s.back() + half;
  double diff2 = 0, ref2 = 0;
  std::size_t cells = 0;
  for (std::size_t k = 0; k < ref.n_times(); ++k) {
    const double t = ref.time_s[k];
    if (t < t_lo || t > t_hi) continue;
    const std::size_t kr = nearest_time_index(rung.time_s, t);
    for (std::size_t j = 0; j < nh; ++j) {
      const double a = rung.vy(kr, j), b = ref.vy(k, j);
      if (!std::isfinite(a) || !std::isfinite(b)) continue;
      diff2 += (a - b) * (a - b);
      ref2 += b * b;
      ++cells;
    }
  }
  if (cells == 0) return unresolved("no time and height bin has data in both fields");
  if (ref2 == 0) return unresolved("the reference field is zero on the common grid");
  return {std::sqrt(diff2 / ref2), true, {}};
}

RungErrors compare(const DrainMeasures& rung, const DrainMeasures& ref) {
  RungErrors e;
  e.within_allowed = true;
  e.consistent = true;
  for (const auto& a : kAllowedErrors) {
    const int i = static_cast<int>(a.metric);
    e.metric[i] = a.metric == Metric::SpacetimeL2 ? relative_l2(rung.field, ref.field)
                                                  : relative_error(metric_value(rung, a.metric), metric_value(ref, a.metric));
    if (!std::isfinite(a.allowed_relative_error)) continue;  // reported, not judged
    const RelativeError& r = e.metric[i];
    if (r.resolved && r.value > a.allowed_relative_error) {
      const std::string why = std::string(a.key) + ": " + fmt_percent(r.value) + " > " + fmt_percent(a.allowed_relative_error);
      e.within_allowed = false;
      e.outside.push_back(why);
      if (!(r.z <= kSignificantZ)) {
        char z[48];
        std::snprintf(z, sizeof z, ", %.2g standard errors", r.z);
        e.consistent = false;
        e.inconsistent.push_back(why + (std::isfinite(r.z) ? z : ", standard errors unknown"));
      }
    } else if (!r.resolved && metric_value(ref, a.metric).resolved) {
      // The reference resolves it and the rung does not: the rung lost the measurement.
      e.within_allowed = false;
      e.outside.push_back(std::string(a.key) + ": " + r.reason);
      e.consistent = false;
      e.inconsistent.push_back(std::string(a.key) + ": " + r.reason);
    }
  }
  e.slant_stack_speed = relative_error(rung.waves.slant_stack_speed_m_per_s, ref.waves.slant_stack_speed_m_per_s);
  e.lag_speed = relative_error(rung.waves.lag_speed_m_per_s, ref.waves.lag_speed_m_per_s);
  e.front_speed = relative_error(rung.waves.front_speed_m_per_s, ref.waves.front_speed_m_per_s);
  e.passage_frequency = relative_error(rung.waves.passage_frequency_hz, ref.waves.passage_frequency_hz);
  e.spectral_frequency = relative_error(rung.waves.spectral_frequency_hz, ref.waves.spectral_frequency_hz);
  return e;
}

}  // namespace silo::app
