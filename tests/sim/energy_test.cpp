// With e = 1 (no damping) and mu = 0 (no friction) the model is conservative: kinetic plus
// Hertz elastic energy must stay constant up to the integrator's error over many collisions.
#include <gtest/gtest.h>

#include "sim/rng.h"
#include "sim_test_helpers.h"

namespace silo::sim {
namespace {
using testing::Body;
using testing::make_engine;

// Hertz elastic energy of one contact: F = k_n sqrt(R*) delta^(3/2)  =>  U = (2/5) k_n sqrt(R*) delta^(5/2).
double hertz_energy(double kn, double reff, double delta) {
  return delta > 0 ? 0.4 * kn * std::sqrt(reff) * std::pow(delta, 2.5) : 0.0;
}

double total_energy(const Engine& e) {
  const Snapshot s = e.snapshot();
  const SimConfig& c = e.config();
  const double kn = 4.0 / 3.0 * effective_youngs_modulus(c.youngs_modulus_pa, c.poisson_ratio);
  const double R = c.radius_m(), m = c.density_kg_per_m3 * 4.0 / 3.0 * M_PI * R * R * R;
  double energy = 0;
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    energy += 0.5 * m * (s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i] + s.vz[i] * s.vz[i]);
    for (double d : {R - s.x[i], R - (c.width_m - s.x[i]), R - s.y[i], R - s.z[i],
                     R - (c.depth_m - s.z[i])})
      energy += hertz_energy(kn, R, d);
    for (std::size_t j = i + 1; j < s.x.size(); ++j) {
      const double r = std::sqrt(std::pow(s.x[i] - s.x[j], 2) + std::pow(s.y[i] - s.y[j], 2) + std::pow(s.z[i] - s.z[j], 2));
      energy += hertz_energy(kn, R / 2, 2 * R - r);
    }
  }
  return energy;  // spins stay zero without friction
}

TEST(Energy, ConservedWithoutDampingAndFriction) {
  SimConfig c = testing::box_config();
  c.width_m = 8;
  c.height_m = 40;  // no lid: the spheres are sent mostly downwards
  c.outlet_width_m = 2;
  c.restitution = 1.0;
  c.friction = 0.0;
  // 30 spheres on a grid with random velocities ~1 m/s: each hits a wall or another sphere about
  // every 2 s / 1 m/s ... over 4 s the set makes several hundred collisions.
  SplitMix64 rng{7};
  std::vector<Body> bodies;
  for (int k = 0; k < 30; ++k)
    bodies.push_back({1.0 + 1.2 * (k % 6), 1.0 + 1.2 * (k / 6), 0.55, rng.uniform(-1, 1), rng.uniform(-1, 0.2), 0});
  Engine e = make_engine(c, bodies);
  const double e0 = total_energy(e);
  double worst = 0;
  for (int k = 0; k < 40; ++k) {
    e.step(1000);
    worst = std::max(worst, std::fabs(total_energy(e) - e0) / e0);
  }
  // Velocity Verlet keeps the energy error bounded, of order (dt / t_contact)^2 ~ (1e-4/0.03)^2 ~ 1e-5
  // per collision in flight; the bound allows 100x that.
  EXPECT_LT(worst, 1e-3);
  EXPECT_GT(e0, 5.0);  // the scene really moves: sum 1/2 m v^2 with <v^2> = 2/3 m^2/s^2
}

}  // namespace
}  // namespace silo::sim
