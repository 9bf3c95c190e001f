// silo run --replicas N: the same scene N times from N different starts, and what the scatter of the
// replicas says about the single-run errors (issue 11, "honest errors").
//
// Replica k runs the scene with protocol.seed = seed + k (k = 0 is the plain run): the seed draws the
// initial positions (the lattice's jitter of ±0.01 d in x and y and the random depth z, or the random
// start's positions and velocities), so every replica settles its own packing (cached per seed by
// app/packing_cache.*). Each goes into OUT/replica_K/ as a `silo run` of its own (run.h5, summary.json;
// frames and movie only for replica 0 unless --render-replicas). OUT/replicas.json holds, for each
// headline number, the mean, the sample standard deviation (the spread), the standard error of the mean,
// every replica's value with its own reported error, and χ²/dof of the values about their
// inverse-variance weighted mean with the replicas' own errors: with dof = n − 1 the errors "cover the
// scatter" when χ² is below the 95 % quantile of χ²(dof); otherwise the output says by what factor
// (sqrt(χ²/dof)) the single-run error falls short.
#pragma once
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "app/commands.h"

namespace silo::app {

// One replica's value of a headline number, with the error its own run reported.
struct ReplicaValue {
  double value = 0;      // NaN when the run could not measure it
  double error = 0;      // one standard error; NaN or <= 0 when the run reports none
  std::string reason;    // why it is unresolved (empty when resolved)
  bool resolved() const;
  bool has_error() const;
};

// The statistics of one headline number over the replicas (only the resolved values count).
struct ReplicaStats {
  int n = 0;                     // resolved values
  double mean = 0;               // plain mean
  double spread = 0;             // sample standard deviation (n − 1), NaN if n < 2
  double sem = 0;                // spread / sqrt(n), NaN if n < 2
  double mean_reported_error = 0;  // mean of the replicas' own errors (NaN if none)
  // χ² = Σ ((x_k − x̄_w) / σ_k)² about the inverse-variance weighted mean x̄_w, dof = n − 1; only when
  // every resolved value has an error and n ≥ 2 (else chi2_valid = false with chi2_reason).
  bool chi2_valid = false;
  std::string chi2_reason;
  double weighted_mean = 0;
  double chi2 = 0;
  int dof = 0;
  double chi2_per_dof = 0;
  double p_value = 0;            // P(χ²(dof) ≥ chi2)
  double chi2_per_dof_95 = 0;    // the 95 % quantile of χ²(dof), over dof
  bool errors_cover = false;     // chi2 ≤ the 95 % quantile
  double error_factor = 0;       // sqrt(χ²/dof): how much larger the scatter is than the reported errors
  std::string verdict;           // one sentence for the output
};

ReplicaStats replica_stats(const std::vector<ReplicaValue>& values);

// P(χ²(dof) ≥ x), the upper tail of the χ² distribution (regularised upper incomplete gamma Q(dof/2, x/2)).
double chi2_upper_tail(double x, int dof);
// The x with chi2_upper_tail(x, dof) = p.
double chi2_quantile_upper(double p, int dof);

// The headline numbers read back from replica summaries (summary.json of each replica, in order) and
// the aggregate: { quantities: { name: { mean, spread, sem, values: [...], chi2, ... } } }.
nlohmann::json aggregate_replicas(const std::vector<nlohmann::json>& summaries, const std::vector<std::uint64_t>& seeds);

// The per-quantity lines of the replica statistics (stdout).
void print_replica_table(const nlohmann::json& aggregate, std::size_t n_summaries);

// silo run --replicas N (N ≥ 2): runs the replicas one after the other and writes OUT/replicas.json.
int replicas_command(const GlobalOptions& g, const RunOptions& o);

}  // namespace silo::app
