// The paper's numbers from a sweep table (sweep.json): per point the replica means, the power-law fits
// (c and f against Γ, c against G, c/c0 against v_G/c0, discharge against G), the 2D Beverloo fit of
// the discharge against D, and each of the paper's claims checked against the table (agrees / differs /
// cannot tell). app/sweep/sweep_figures.h draws and reports them.
#pragma once
#include <nlohmann/json.hpp>

#include <limits>
#include <string>
#include <vector>

#include "analysis/fits.h"

namespace silo::app {

// One point of the grid: its scene values and the replica means of what the figures need.
struct SweepPointValues {
  std::string label;
  double gravity_g = 0, youngs_modulus_pa = 0, outlet_width_m = 0, diameter_m = 1;
  double gamma = 0, c0_m_per_s = 0, grain_speed_m_per_s = 0;
  // mean, error (the replicas' spread when ≥ 2 resolved, else the single run's own error; at least the
  // sweep's pooled relative replica spread times the mean, SweepFits::pooled_*), replicas resolved
  double c = 0, c_err = 0, f = 0, f_err = 0, w = 0, w_err = 0;
  int c_n = 0, f_n = 0, w_n = 0;
  double phi = 0, z = 0, max_overlap = 0, inertial_bulk = 0;  // NaN where absent
  int warnings = 0;                                             // summed over replicas
};

// A claim of the paper and what the sweep says about it.
struct SweepClaim {
  std::string claim;    // the paper's words
  std::string verdict;  // "agrees", "differs" or "cannot tell"
  std::string measured; // what the sweep measured, with numbers
};

// All fits of a sweep.
struct SweepFits {
  std::vector<SweepPointValues> points;
  // The replicas' relative spread pooled over the points that have two or more (sqrt of the (n − 1)-
  // weighted mean of (spread/mean)²), and how many points it pools: a single run's own error covers one
  // flow history only, and packings of the same scene scatter more (docs/analysis.md), so every point
  // carries at least this spread. NaN (0 points) where nothing is replicated.
  double pooled_c = std::numeric_limits<double>::quiet_NaN(), pooled_f = std::numeric_limits<double>::quiet_NaN(),
         pooled_w = std::numeric_limits<double>::quiet_NaN();
  int pooled_c_points = 0, pooled_f_points = 0, pooled_w_points = 0;
  analysis::PowerLawFit c_vs_gamma, f_vs_gamma, c_over_c0_vs_vg_over_c0, discharge_vs_g;
  analysis::BeverlooFit beverloo;
  std::vector<SweepClaim> claims;
};

// A number with `digits` significant digits (%g), as the report and the figures print them.
std::string fmt(double v, int digits = 3);

// Reads the points of a sweep table (the `points` means, and the rows for their scene values).
std::vector<SweepPointValues> sweep_point_values(const nlohmann::json& table);

// The fits and the claims over those points.
SweepFits fit_sweep(const nlohmann::json& table);

}  // namespace silo::app
