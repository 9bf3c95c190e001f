// The time step rule (time.dt_rule): "fixed" keeps time.dt_s as given (the paper's 1e-4 s for
// every stiffness); "contact" takes it from the duration of a Hertz collision in the scene, so
// that soft scenes, whose contacts last long, take far fewer steps for the same accuracy.
//
// Hertz collision of two equal spheres (R* = R/2, m* = m/2) meeting at speed v (elastic part,
// Johnson, Contact Mechanics, eq. 11.24):
//   t_c = 2.868 (m*^2 / (R* E*^2 v))^(1/5)
// with v the scene's free-fall grain speed v_G = sqrt(2 G d) (analysis/derived.h). The rule is
//   dt = time.dt_contact_fraction * t_c        (default 1/50: 50 steps per collision)
// capped at the stability limit 0.2 t_Rayleigh that validate() enforces.
#pragma once
#include "sim/config.h"

namespace silo::sim {

// The collision speed the rule assumes, m/s: sqrt(2 G d) (at least 1e-3 m/s, so G = 0 works).
double contact_reference_speed_m_per_s(const SimConfig& cfg);
// Hertz collision duration at that speed, s.
double hertz_contact_time_s(const SimConfig& cfg);
// The step the "contact" rule gives, s.
double contact_rule_dt_s(const SimConfig& cfg);
// With dt_rule = Contact, set cfg.dt_s from the rule; with Fixed, leave it. Returns cfg.dt_s.
double apply_time_step_rule(SimConfig& cfg);

}  // namespace silo::sim
