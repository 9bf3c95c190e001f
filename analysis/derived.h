// Derived scene numbers: Γ, the continuum sound speed c0, the free-fall grain speed v_G and ratios.
//
// Definitions (docs/analysis.md):
//   Γ   = ρ G d / E                   (dimensionless; numerically G/E for ρ = d = 1)
//   c0  = sqrt(E / ρ)                 (longitudinal sound speed of the solid, m/s)
//   v_G = sqrt(2 G d)                 (speed of a grain after falling one diameter from rest, m/s)
//   v_outlet = sqrt(2 G D)            (after falling one outlet width; the scale of the exit flow)
// Only ratios and exponents enter the paper's comparisons, so the constant in v_G does not change a fitted
// exponent of c/c0 against v_G/c0 (it moves the prefactor only).
#pragma once
#include "analysis/wave_report.h"

namespace silo::sim {
struct SimConfig;
}

namespace silo::analysis {

// The derived numbers of one scene.
struct Derived {
  double gamma = kNaN;                       // Γ = ρ G d / E
  double c0_m_per_s = kNaN;                  // sqrt(E/ρ)
  double grain_speed_m_per_s = kNaN;         // v_G = sqrt(2 G d)
  double outlet_fall_speed_m_per_s = kNaN;   // sqrt(2 G D)
  double grain_speed_over_c0 = kNaN;         // v_G / c0
  double gravity_m_per_s2 = kNaN;            // G
};

// Γ, c0, v_G and v_G/c0 of a scene.
Derived derived(const sim::SimConfig& config);

// c / c0 for a measured speed (NaN if either is not finite).
double speed_over_c0(const Derived& d, double speed_m_per_s);

}  // namespace silo::analysis
