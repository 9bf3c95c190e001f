// SimConfig: every physical and protocol parameter of a silo scene, in SI units.
// The TOML key of each field is given in its comment (app/scene_keys.cpp maps them).
#pragma once
#include <cstdint>
#include <string>

namespace silo::sim {

inline constexpr double kEarthGravity = 9.8;  // g in m/s^2, as in the paper

enum class InitMethod { Random, Lattice };           // protocol.init = "random" | "lattice"
enum class Dimension { Quasi2D, Strict2D };          // model.dimension = "quasi2d" | "2d"
enum class Precision { Double, Mixed };              // model.precision = "double" | "mixed"
enum class TimeStepRule { Fixed, Contact };         // time.dt_rule = "fixed" | "contact" (sim/time_step.h)

struct SimConfig {
  // particles.*
  int count = 30000;                       // particles.count
  double diameter_m = 1.0;                 // particles.diameter_m
  double density_kg_per_m3 = 1.0;          // particles.density_kg_per_m3
  double youngs_modulus_pa = 1e5;          // particles.youngs_modulus_pa  (E)
  double poisson_ratio = 2.0 / 7.0;        // particles.poisson_ratio      (nu)
  double restitution = 0.66;               // particles.restitution        (e)
  double friction = 0.5;                   // particles.friction           (mu)
  // silo.*
  double width_m = 63.1;                   // silo.width_m   (x)
  double height_m = 700.0;                 // silo.height_m  (y, gravity along -y)
  double depth_m = 1.1;                    // silo.depth_m   (z, front/back walls)
  double outlet_width_m = 15.0;            // silo.outlet_width_m (D, centred at width/2)
  double hopper_half_angle_deg = 0.0;      // silo.hopper_half_angle_deg (θ from the vertical of a wedge above the outlet; 0 = flat floor)
  // gravity.*
  double gravity_g = 1.0;                  // gravity.g  (multiples of g = 9.8 m/s^2)
  // time.*
  double dt_s = 1e-4;                      // time.dt_s (with dt_rule = contact: set from the rule)
  TimeStepRule dt_rule = TimeStepRule::Fixed;  // time.dt_rule
  double dt_contact_fraction = 0.02;       // time.dt_contact_fraction (dt = fraction * Hertz collision time)
  // neighbours.*
  double skin_m = 0.2;                     // neighbours.skin_m (Verlet skin)
  int sort_every_rebuilds = 20;            // neighbours.sort_every (spatial re-sort period, 0 = never)
  // protocol.*
  InitMethod init = InitMethod::Lattice;   // protocol.init
  std::uint64_t seed = 1;                  // protocol.seed
  double init_speed_m_per_s = 1.0;         // protocol.init_speed_m_per_s (random initial velocities)
  double settle_ke_per_particle_j = 1e-5;  // protocol.settle_ke_j (kinetic energy per particle to stop settling)
  double settle_max_time_s = 40.0;         // protocol.settle_max_time_s
  double settle_damping_per_s = 2.0;       // protocol.settle_damping_per_s (temporary drag while settling)
  double settle_extension = 1.0;           // protocol.settle_extension (low-drag extension, in units of settle_max_time_s; 0 = none)
  double drain_time_s = 5.0;               // protocol.drain_time_s
  // model.*
  Dimension dimension = Dimension::Quasi2D;  // model.dimension
  Precision precision = Precision::Double;   // model.precision
  // run.*
  int threads = 0;                         // run.threads (0 = all cores)

  double radius_m() const { return 0.5 * diameter_m; }
  double gravity_m_per_s2() const { return gravity_g * kEarthGravity; }
};

}  // namespace silo::sim
