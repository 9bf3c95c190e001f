#include "analysis/derived.h"

#include <cmath>

#include "sim/config.h"

namespace silo::analysis {

Derived derived(const sim::SimConfig& c) {
  Derived d;
  const double g = c.gravity_m_per_s2();
  d.gravity_m_per_s2 = g;
  d.gamma = c.density_kg_per_m3 * g * c.diameter_m / c.youngs_modulus_pa;
  d.c0_m_per_s = std::sqrt(c.youngs_modulus_pa / c.density_kg_per_m3);
  d.grain_speed_m_per_s = std::sqrt(2.0 * g * c.diameter_m);
  d.outlet_fall_speed_m_per_s = std::sqrt(2.0 * g * c.outlet_width_m);
  d.grain_speed_over_c0 = d.grain_speed_m_per_s / d.c0_m_per_s;
  return d;
}

double speed_over_c0(const Derived& d, double speed_m_per_s) { return speed_m_per_s / d.c0_m_per_s; }

}  // namespace silo::analysis
