// Discharge: the rate at which particles leave through the outlet, after the start-up transient.
#pragma once
#include <span>
#include <string>

#include "analysis/wave_report.h"

namespace silo::analysis {

// How much of the record to skip and how to estimate the error.
struct DischargeOptions {
  double transient_fraction = 0.2;   // skip this fraction of (last exit − opening) ...
  double transient_min_s = 0.0;      // ... but at least this long
  int blocks = 10;                   // batch-means blocks for the error
  int min_exits = 20;                // exits needed in the fitted window
};

// The steady discharge rate.
struct RateFit {
  bool valid = false;
  double rate_per_s = kNaN;          // (n − 1) / (t_n − t_1) over the exits in the window
  double rate_err_per_s = kNaN;      // batch means: std of the block rates / sqrt(blocks)
  double slope_rate_per_s = kNaN;    // least-squares slope of the count N(t) against t (cross-check)
  double fit_start_s = kNaN;         // window start (opening + transient)
  double fit_end_s = kNaN;           // window end (last exit)
  int n_used = 0;                    // exits in the window
  std::string reason;                // why it is invalid
};

// Fits the rate to exit times (any order; those before t_open are ignored). For a steady counting
// process the batch-means error tends to sqrt(N)/T for Poisson exits and is smaller for regular ones.
RateFit fit_discharge(std::span<const double> exit_times_s, double t_open_s, const DischargeOptions& options = {});

}  // namespace silo::analysis
