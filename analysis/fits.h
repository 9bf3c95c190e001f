// Least-squares fits: straight lines, power laws (log-log) and the Beverloo discharge law.
#pragma once
#include <span>
#include <string>

#include "analysis/wave_report.h"

namespace silo::analysis {

// y = intercept + slope · x, with standard errors.
struct LineFit {
  bool valid = false;            // false with fewer than 3 points or a degenerate x
  double slope = kNaN, slope_err = kNaN;
  double intercept = kNaN, intercept_err = kNaN;
  double covariance = kNaN;      // cov(intercept, slope)
  double chi2_reduced = kNaN;    // Σ w r² / (n − 2) (with unit weights: the residual variance)
  int n = 0;                     // points used
};

// Weighted least squares (weights w_i = 1/σ_i²; empty sigmas = unit weights). With sigmas, the
// covariance is (XᵀWX)⁻¹ scaled by max(1, χ²_red); without, by the residual variance.
LineFit fit_line(std::span<const double> xs, std::span<const double> ys, std::span<const double> y_sigmas = {});

// y = prefactor · x^exponent, fitted as a line in (ln x, ln y); points with x ≤ 0 or y ≤ 0 are skipped.
struct PowerLawFit {
  bool valid = false;
  double exponent = kNaN, exponent_err = kNaN;
  double prefactor = kNaN, prefactor_err = kNaN;  // prefactor_err = prefactor · σ(ln prefactor)
  double chi2_reduced = kNaN;
  int n = 0;
  std::string reason;            // why it is invalid
  // prefactor · x^exponent.
  double operator()(double x) const;
};

// Power-law fit in log-log; y_sigmas (optional) are absolute errors of y, used as σ_ln y = σ_y / y.
PowerLawFit fit_power_law(std::span<const double> xs, std::span<const double> ys, std::span<const double> y_sigmas = {});

// One silo run for the Beverloo fit.
struct BeverlooRun {
  double gravity_m_per_s2 = 0;   // G
  double outlet_width_m = 0;     // D
  double diameter_m = 1;         // d
  double rate_per_s = 0;         // W, particles per second
  double rate_err_per_s = 0;     // its error (0 = unknown)
};

// W = C sqrt(G) (D − k d)^{3/2} (2D Beverloo; C in particles s⁻¹ m⁻², k dimensionless).
struct BeverlooFit {
  bool valid = false;
  double c = kNaN, c_err = kNaN;
  double k = kNaN, k_err = kNaN;
  double covariance = kNaN;      // cov(C, k)
  double chi2_reduced = kNaN;
  int n = 0;
  std::string reason;
  // Predicted rate for one run's G, D, d.
  double predict(double gravity_m_per_s2, double outlet_width_m, double diameter_m) const;
};

// Fits C and k over several runs (at least 3, with at least two outlet widths): a linear start from
// (W/√G)^{2/3} = C^{2/3} D − C^{2/3} k d, then Gauss–Newton on W itself with weights 1/σ_W²
// (unit weights if any error is missing); the covariance as in fit_line.
BeverlooFit fit_beverloo(std::span<const BeverlooRun> runs);

}  // namespace silo::analysis
