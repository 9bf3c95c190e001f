// The fidelity ladder (issue 6): every rung — mixed precision, strict 2D, the contact-time step,
// and their combination — against the physics the reference is tested on: restitution measured
// from a collision, energy kept without damping, and the hard cases of PHYSICS.md at 20 g
// (finite, every particle inside, overlaps within the model's range, the silo drains).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sim/time_step.h"
#include "sim/validate.h"
#include "sim_test_helpers.h"

namespace silo::sim {
namespace {
using testing::Body;
using testing::box_config;
using testing::make_engine;

struct Rung {
  const char* name;
  Precision precision;
  Dimension dimension;
  TimeStepRule dt_rule;
};

SimConfig with_rung(SimConfig c, const Rung& r) {
  c.precision = r.precision;
  c.dimension = r.dimension;
  c.dt_rule = r.dt_rule;
  apply_time_step_rule(c);
  return c;
}

class Ladder : public ::testing::TestWithParam<Rung> {};

// Head-on pair collision in the plane z = 0.55 (the mid-plane): e = 0.66 within 1% on every rung.
TEST_P(Ladder, RestitutionOfAPairCollision) {
  for (double v : {0.3, 3.0}) {
    SimConfig c = with_rung(box_config(), GetParam());
    Engine e = make_engine(c, {{9.45, 10, 0.55, v / 2}, {10.55, 10, 0.55, -v / 2}});
    e.step(static_cast<int>((0.1 / v + 0.2) / c.dt_s));
    const auto s = e.snapshot();
    EXPECT_NEAR((s.vx[1] - s.vx[0]) / v, 0.66, 0.0066) << GetParam().name << ", impact " << v << " m/s, dt " << c.dt_s;
    EXPECT_NEAR(s.vx[0] + s.vx[1], 0.0, 1e-9 * v);
  }
}

// No damping and no friction (e = 1, mu = 0): a sphere bouncing between the side walls and a
// partner keeps its kinetic energy within 0.5% over many collisions.
TEST_P(Ladder, EnergyKeptWithoutDamping) {
  SimConfig c = box_config();
  c.restitution = 1.0;
  c.friction = 0.0;
  c = with_rung(c, GetParam());
  Engine e = make_engine(c, {{5.0, 10, 0.55, 2.0, 0.3}, {10.0, 10.2, 0.55, -1.0, -0.2}});
  const double ke0 = e.kinetic_energy_j();
  e.step(static_cast<int>(8.0 / c.dt_s));
  EXPECT_NEAR(e.kinetic_energy_j() / ke0, 1.0, 5e-3) << GetParam().name;
}

// The hard cases at 20 g, as hard_cases_test.cpp runs the reference: the softest (E = 1e4,
// overlaps far beyond Hertz's validity) and the stiffest (E = 1e7).
// The strict 2D model carries the softest case too, deeper: without the front and back walls, whose
// friction holds part of the column (Janssen), the floor takes more of the weight (delta > R; it
// stopped there while the model's range ended at delta = R).
TEST_P(Ladder, HardCasesAtTwentyG) {
  for (double E : {1e4, 1e7}) {
    SimConfig c = testing::small_silo_config();
    c.count = 110;
    c.gravity_g = 20;
    c.youngs_modulus_pa = E;
    c.settle_max_time_s = 0.5;
    c = with_rung(c, GetParam());
    ASSERT_TRUE(validate(c).empty()) << GetParam().name << " E = " << E;
    Engine e(c);
    settle(e);
    open_and_reset(e);
    ASSERT_NO_THROW(e.step(static_cast<int>(0.2 / c.dt_s))) << GetParam().name << " E = " << E;
    const Snapshot s = e.snapshot();
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      ASSERT_TRUE(std::isfinite(s.x[i]) && std::isfinite(s.vy[i]));
      EXPECT_GE(s.x[i], 0.0);
      EXPECT_LE(s.x[i], c.width_m);
      if (c.dimension == Dimension::Strict2D) {
        EXPECT_EQ(s.z[i], 0.5 * c.depth_m);
      }
    }
    // Quasi-2D: below R (0.85 at E = 1e4); strict 2D: deeper (1.1), inside the range (1.9).
    EXPECT_LT(e.max_overlap_seen(), c.dimension == Dimension::Strict2D ? Engine::kOverlapLimit : 1.0) << GetParam().name << " E = " << E;
    EXPECT_GT(e.exits().size(), 0u) << GetParam().name << " E = " << E;
    std::printf("%-18s E = %.0e: dt = %.2e s, max delta/R = %.3f, %zu out in 0.2 s\n", GetParam().name, E, c.dt_s,
                e.max_overlap_seen(), e.exits().size());
  }
}

INSTANTIATE_TEST_SUITE_P(
    Rungs, Ladder,
    ::testing::Values(Rung{"reference", Precision::Double, Dimension::Quasi2D, TimeStepRule::Fixed},
                      Rung{"mixed", Precision::Mixed, Dimension::Quasi2D, TimeStepRule::Fixed},
                      Rung{"2d", Precision::Double, Dimension::Strict2D, TimeStepRule::Fixed},
                      Rung{"contact_dt", Precision::Double, Dimension::Quasi2D, TimeStepRule::Contact},
                      Rung{"all", Precision::Mixed, Dimension::Strict2D, TimeStepRule::Contact}),
    [](const ::testing::TestParamInfo<Rung>& i) { return std::string(i.param.name); });

// A quasi-2D state continued in the strict 2D model lands on the mid-plane and stays there.
TEST(Ladder2D, QuasiTwoDCheckpointIsFlattened) {
  SimConfig c = testing::small_silo_config();
  c.count = 200;
  Engine q(c);
  q.step(200);
  const Checkpoint cp = q.checkpoint();
  SimConfig flat = c;
  flat.dimension = Dimension::Strict2D;
  Engine e(flat, cp);
  e.step(500);
  const Snapshot s = e.snapshot();
  for (std::size_t i = 0; i < s.z.size(); ++i) {
    ASSERT_EQ(s.z[i], 0.55);
    ASSERT_EQ(s.vz[i], 0.0);
  }
}

// A time step beyond the stability limit is refused, on the contact rule too (the rule caps
// itself at the limit, so a fraction that would exceed it still gives a valid step).
TEST(LadderTimeStep, ContactRuleKeepsToTheLimit) {
  SimConfig c;
  c.youngs_modulus_pa = 1e7;
  c.gravity_g = 0.1;
  c.dt_rule = TimeStepRule::Contact;
  c.dt_contact_fraction = 0.2;
  apply_time_step_rule(c);
  EXPECT_LE(c.dt_s, Engine::max_stable_dt_s(c));
  EXPECT_TRUE(validate(c).empty());
  SimConfig fixed;
  fixed.dt_s = 1.01 * Engine::max_stable_dt_s(fixed);
  const auto issues = validate(fixed);
  ASSERT_FALSE(issues.empty());
  EXPECT_EQ(issues[0].key, "time.dt_s");
  EXPECT_NE(issues[0].message.find("stability limit"), std::string::npos);
}

// t_c = 2.868 (m*^2 / (R* E*^2 v))^(1/5) by hand for the default material at E = 1e5, G = 1:
// m* = pi/12 kg, R* = 0.25 m, E* = 1e5 / (2 (1 - (2/7)^2)) = 54444 Pa, v = sqrt(2 * 9.8 * 1) m/s.
TEST(LadderTimeStep, HertzContactTimeByHand) {
  SimConfig c;
  const double m = M_PI / 12, r = 0.25, es = 1e5 / (2 * (1 - 4.0 / 49)), v = std::sqrt(19.6);
  const double tc = 2.868 * std::pow(m * m / (r * es * es * v), 0.2);
  EXPECT_NEAR(hertz_contact_time_s(c), tc, 1e-12);
  EXPECT_NEAR(contact_rule_dt_s(c), 0.02 * tc, 1e-12);
}

}  // namespace
}  // namespace silo::sim
