// Head-on collisions measured in the engine: with the coeff_restitution damping the rebound
// speed over the impact speed is e = 0.66 at every impact speed (PHYSICS.md), both between two
// particles and against a wall.
#include <gtest/gtest.h>

#include "sim_test_helpers.h"

namespace silo::sim {
namespace {
using testing::Body;
using testing::box_config;
using testing::make_engine;

class Restitution : public ::testing::TestWithParam<double> {};

TEST_P(Restitution, ParticleParticleHeadOn) {
  const double v = GetParam();
  const double z = 0.55;
  // Two spheres 0.1 m apart approaching at +-v/2 along x; gravity off.
  Engine e = make_engine(box_config(), {{9.45, 10, z, v / 2}, {10.55, 10, z, -v / 2}});
  // Contact lasts ~2.87 (m*^2/(R* E*^2 v))^(1/5) ~ 0.03-0.05 s; run until apart again.
  e.step(static_cast<int>((0.1 / v + 0.2) / 1e-4));
  const auto s = e.snapshot();
  const double e_measured = (s.vx[1] - s.vx[0]) / v;
  EXPECT_NEAR(e_measured, 0.66, 0.005) << "impact speed " << v;
  EXPECT_NEAR(s.vx[0] + s.vx[1], 0.0, 1e-12);  // momentum
}

TEST_P(Restitution, ParticleWallHeadOn) {
  const double v = GetParam();
  // A sphere 0.05 m from the wall x = 0 moving towards it.
  Engine e = make_engine(box_config(), {{0.55, 10, 0.55, -v}});
  e.step(static_cast<int>((0.05 / v + 0.2) / 1e-4));
  const auto s = e.snapshot();
  EXPECT_NEAR(s.vx[0] / v, 0.66, 0.005) << "impact speed " << v;
}

INSTANTIATE_TEST_SUITE_P(ImpactSpeeds, Restitution, ::testing::Values(0.1, 0.3, 1.0, 3.0));

// Spheres created overlapping (a hard case) push apart without NaN or tunnelling.
TEST(Collision, CreatedOverlappingSeparate) {
  Engine e = make_engine(box_config(), {{9.7, 10, 0.55}, {10.3, 10, 0.55}});  // delta/R = 0.8
  e.step(3000);
  const auto s = e.snapshot();
  EXPECT_TRUE(std::isfinite(s.x[0]) && std::isfinite(s.x[1]));
  EXPECT_GT(s.x[1] - s.x[0], 1.0);  // apart
  EXPECT_LT(s.x[0], s.x[1]);        // not through each other
}

}  // namespace
}  // namespace silo::sim
