#include "sim/time_step.h"

#include <algorithm>
#include <cmath>

#include "sim/contact_model.h"
#include "sim/engine.h"

namespace silo::sim {

double contact_reference_speed_m_per_s(const SimConfig& cfg) {
  return std::max(1e-3, std::sqrt(2.0 * cfg.gravity_m_per_s2() * cfg.diameter_m));
}

// t_c = 2.868 (m*^2 / (R* E*^2 v))^(1/5),  R* = R/2, m* = m/2
double hertz_contact_time_s(const SimConfig& cfg) {
  const double R = cfg.radius_m();
  const double m = cfg.density_kg_per_m3 * 4.0 / 3.0 * M_PI * R * R * R;
  const double reff = 0.5 * R, meff = 0.5 * m;
  const double estar = effective_youngs_modulus(cfg.youngs_modulus_pa, cfg.poisson_ratio);
  const double v = contact_reference_speed_m_per_s(cfg);
  return 2.868 * std::pow(meff * meff / (reff * estar * estar * v), 0.2);
}

double contact_rule_dt_s(const SimConfig& cfg) {
  return std::min(cfg.dt_contact_fraction * hertz_contact_time_s(cfg), Engine::max_stable_dt_s(cfg));
}

double apply_time_step_rule(SimConfig& cfg) {
  if (cfg.dt_rule == TimeStepRule::Contact) cfg.dt_s = contact_rule_dt_s(cfg);
  return cfg.dt_s;
}

}  // namespace silo::sim
