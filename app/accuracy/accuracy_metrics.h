// The comparisons of `silo accuracy`: what a drain measured, its relative errors against the
// reference, and the allowed error of each metric (one table, kAllowedErrors; docs/accuracy.md).
//
//   relative error       e = |x_rung − x_ref| / |x_ref|                       (unresolved if either is)
//   spacetime L2         e = sqrt( Σ_{k,j} (vy_rung(t̃_k, h_j) − vy_ref(t_k, h_j))² / Σ_{k,j} vy_ref(t_k, h_j)² )
//                        over the reference's sample times t_k within the rung's record, t̃_k the rung's
//                        sample time nearest to t_k, and the bins j where both fields have data.
//   significance         z = |x_rung − x_ref| / sqrt(σ_rung² + σ_ref²)          (σ: the standard errors)
// A rung keeps within the allowed errors when every metric the reference resolves is resolved by the
// rung too and within its bound; a metric without a bound (the spacetime L2) is reported, not judged.
// A rung is consistent with the reference when every such metric is within its bound or its difference
// is not significant (z ≤ kSignificantZ): on a short drain the measurements' own errors (and the
// chaos floor the replica shows) can be larger than a bound, and then only significance can tell.
#pragma once
#include <array>
#include <span>
#include <string>
#include <vector>

#include "analysis/discharge.h"
#include "analysis/spacetime.h"
#include "analysis/wave_report.h"

namespace silo::app {

// The metrics compared between a rung and the reference.
enum class Metric { DischargeRate, WaveSpeed, WaveFrequency, BulkPhi, SpacetimeL2 };
inline constexpr int kMetricCount = 5;

struct AllowedError {
  Metric metric;
  const char* key;                    // JSON key, e.g. "discharge_rate"
  const char* label;                  // table and plot label
  double allowed_relative_error;      // NaN = not bounded on its own
  const char* why;                    // one line on the bound
};

// The allowed relative error of each metric.
inline constexpr std::array<AllowedError, kMetricCount> kAllowedErrors = {{
    {Metric::DischargeRate, "discharge_rate", "discharge", 0.02, "the issue's bound: the rate and its Beverloo constant to 2%"},
    {Metric::WaveSpeed, "wave_speed", "wave speed", 0.05, "the issue's bound for c"},
    {Metric::WaveFrequency, "wave_frequency", "frequency", 0.10, "fronts are counted (a few per second), so looser"},
    {Metric::BulkPhi, "bulk_phi", "bulk phi", 0.01, "phi is the packing itself: a 1% change is a different packing"},
    {Metric::SpacetimeL2, "spacetime_l2", "spacetime L2", analysis::kNaN,
     "chaotic flow: not bounded on its own, read next to the replica's"},
}};

inline constexpr double kSignificantZ = 2.0;  // a difference beyond 2 combined standard errors is significant

// The allowed-error row of a metric.
const AllowedError& allowed_error(Metric m);

// What one drain measured.
struct DrainMeasures {
  analysis::RateFit discharge;                 // fit_discharge of the exit times (t = 0 at the opening)
  analysis::WaveReport waves;                  // analyze_spacetime of the field with the scene's tracker settings
  analysis::Measured bulk_phi;                 // mean bulk φ over the drain's snapshots ± standard error
  analysis::SpacetimeField field;              // the sampled spacetime field
};

// The value of a metric in a drain (the spacetime L2 has none: it is a comparison).
analysis::Measured metric_value(const DrainMeasures& d, Metric m);

// A relative error, or why there is none.
struct RelativeError {
  double value = analysis::kNaN;               // NaN when unresolved
  bool resolved = false;
  std::string reason;                          // why unresolved
  double z = analysis::kNaN;                   // |Δ| in combined standard errors (NaN when an error is unknown)
};

// |rung − ref| / |ref|; unresolved (with the reason) when either value is, or the reference is 0.
RelativeError relative_error(const analysis::Measured& rung, const analysis::Measured& ref);
// Index of the time in the increasing list closest to t (the earlier one on a tie); times must not be empty.
std::size_t nearest_time_index(std::span<const double> times_s, double t_s);
// Relative L2 difference of the vy fields (file comment), resampling the rung at the nearest time.
RelativeError relative_l2(const analysis::SpacetimeField& rung, const analysis::SpacetimeField& ref);

// A rung's errors against the reference, and the verdict.
struct RungErrors {
  std::array<RelativeError, kMetricCount> metric;  // in kAllowedErrors order
  // The individual estimators (reported, not judged): slant stack, lag, fronts; passage, spectral.
  RelativeError slant_stack_speed, lag_speed, front_speed, passage_frequency, spectral_frequency;
  bool within_allowed = false;
  std::vector<std::string> outside;                // metrics that broke the verdict, with why
  bool consistent = false;                         // every judged metric within its bound or not significant
  std::vector<std::string> inconsistent;           // metrics that broke it, with why
};

// Compares a drain with the reference's.
RungErrors compare(const DrainMeasures& rung, const DrainMeasures& ref);

}  // namespace silo::app
