// A sphere on the floor: resting overlap, sliding into rolling, and a sphere at an outlet corner.
#include <gtest/gtest.h>

#include "sim_test_helpers.h"

namespace silo::sim {
namespace {
using testing::Body;
using testing::box_config;
using testing::make_engine;

SimConfig floor_config() {
  SimConfig c = box_config();
  c.gravity_g = 1.0;
  return c;
}

// At rest the wall's Hertz force carries the weight: k_n sqrt(R delta) delta = m g, so
// delta = (m g / (k_n sqrt(R)))^(2/3). E = 1e5: k_n = 98/135 E = 72592.6 N/m^(3/2), R = 0.5 m,
// m = pi/6 kg, g = 9.8: m g = 5.1313 N, k_n sqrt(R) = 51330.5, ratio 9.9966e-5 -> delta = 2.1539e-3 m.
TEST(Floor, RestingSphereBalancesItsWeight) {
  Engine e = make_engine(floor_config(), {{5.0, 0.5, 0.55}});
  e.step(20000);  // 2 s: the bounce is damped out
  const auto s = e.snapshot();
  const double m = M_PI / 6.0, kn = 98.0 / 135.0 * 1e5;
  const double expected = std::pow(m * 9.8 / (kn * std::sqrt(0.5)), 2.0 / 3.0);
  EXPECT_NEAR(expected, 2.1539e-3, 1e-6);
  EXPECT_NEAR(0.5 - s.y[0], expected, 1e-3 * expected);
  EXPECT_NEAR(s.vy[0], 0.0, 1e-6);
}

// Launched sliding at v0 with no spin, friction slows the centre and spins the sphere up until it
// rolls. Angular momentum about the contact point is conserved (friction acts there):
// m v0 R = m v R + I v/R with I = 2/5 m R^2  =>  v = v0 / (1 + 2/5) = 5/7 v0.
TEST(Floor, SlidingSphereEndsRollingAtFiveSeventhsOfLaunchSpeed) {
  const double v0 = 1.0, delta = 2.1539e-3;
  Engine e = make_engine(floor_config(), {{2.0, 0.5 - delta, 0.55, v0}});
  // While sliding, |F_t| = mu F_n = 0.5 m g: deceleration 0.5 g. Sliding ends after
  // t = (2/7) v0 / (0.5 g) = 0.058 s; run 0.5 s.
  e.step(100);
  EXPECT_NEAR(e.particles().fx[0], -0.5 * M_PI / 6.0 * 9.8, 0.02 * 0.5 * M_PI / 6.0 * 9.8);  // saturated
  e.step(4900);
  const auto s = e.snapshot();
  EXPECT_NEAR(s.vx[0], 5.0 / 7.0 * v0, 0.005 * v0);
  // Rolling without slipping: v + R w_z = 0.
  EXPECT_NEAR(s.vx[0] + 0.5 * e.particles().wz[0], 0.0, 0.005 * v0);
}

// A sphere touching an outlet edge (a corner along z) is pushed along the line from the edge to
// its centre. Edge at x_l = (20 - 4)/2 = 8; centre (8.3, 0.3): distance 0.4243, normal (0.7071, 0.7071).
TEST(Floor, OutletCornerPushesAlongTheLineFromTheEdge) {
  SimConfig c = box_config();
  Engine e = make_engine(c, {{8.3, 0.3, 0.55}}, /*outlet_open=*/true);
  const double fx = e.particles().fx[0], fy = e.particles().fy[0];
  EXPECT_GT(fx, 0.0);
  EXPECT_NEAR(fx, fy, 1e-9 * std::fabs(fx));
  // Magnitude: delta = 0.5 - 0.42426 = 0.075736, F = k_n sqrt(R delta) delta.
  const double delta = 0.5 - std::sqrt(0.18);
  EXPECT_NEAR(std::hypot(fx, fy), 98.0 / 135.0 * 1e5 * std::sqrt(0.5 * delta) * delta, 1e-6 * std::hypot(fx, fy));
  // With the plug in the bottom is flat there: the force is straight up, from delta = 0.2.
  Engine closed = make_engine(c, {{8.3, 0.3, 0.55}}, /*outlet_open=*/false);
  EXPECT_NEAR(closed.particles().fx[0], 0.0, 1e-12);
  EXPECT_NEAR(closed.particles().fy[0], 98.0 / 135.0 * 1e5 * std::sqrt(0.5 * 0.2) * 0.2, 1e-6 * closed.particles().fy[0]);
}

// A sphere dropped onto the corner bounces off it and falls through the outlet; it is then removed
// and counted with its exit time.
TEST(Floor, ParticleFallingThroughOutletIsCounted) {
  SimConfig c = floor_config();
  Engine e = make_engine(c, {{10.0, 2.0, 0.55}}, /*outlet_open=*/true);
  // Falls 2 + 1 = 3 m to the exit plane y = -1: t = sqrt(2 * 3 / 9.8) = 0.7825 s.
  e.step(9000);
  ASSERT_EQ(e.exits().size(), 1u);
  EXPECT_EQ(e.particle_count(), 0u);
  EXPECT_NEAR(e.exits()[0].time_s, std::sqrt(6.0 / 9.8), 2e-4);
}

// Below the floor beside the outlet is outside the silo. A sphere 0.4 m down and 0.1 m beside the
// outlet's edge x_l = 8 (nearer to the line below the edge than to the floor's top) left through the
// outlet and drifted under the edge: it feels no floor, falls to the exit plane and is counted. Before,
// the floor's top pushed it from delta/R = 1.8, beyond the model's range (the paper scene at G = 10 g,
// E = 1e4 stopped so at 1.63 s of drain: "left the silo through a wall (floor)" at 0.04 m beside the
// edge, 0.81 m down). One 0.1 m down and 0.5 m beside it was pressed into the floor from above: the
// top pushes it up from delta = R + 0.1.
TEST(Floor, ASphereUnderAnOutletEdgeHasLeftAndOnePressedIntoTheFloorIsPushedUp) {
  SimConfig c = floor_config();
  Engine under = make_engine(c, {{7.9, -0.4, 0.55}}, /*outlet_open=*/true);
  EXPECT_NEAR(under.particles().fy[0], -M_PI / 6.0 * 9.8, 1e-9);  // gravity alone
  EXPECT_EQ(under.particles().fx[0], 0.0);
  under.step(5000);  // 0.6 m of free fall: 0.35 s
  ASSERT_EQ(under.exits().size(), 1u);
  Engine pressed = make_engine(box_config(), {{7.5, -0.1, 0.55}}, /*outlet_open=*/true);
  EXPECT_EQ(pressed.particles().fx[0], 0.0);
  EXPECT_NEAR(pressed.particles().fy[0], 98.0 / 135.0 * 1e5 * std::sqrt(0.5 * 0.6) * 0.6, 1e-9 * pressed.particles().fy[0]);
}

}  // namespace
}  // namespace silo::sim
