// During a run: a non-finite state or a particle outside the silo stops the run with the step,
// the particle's tag and the value.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "sim_test_helpers.h"

namespace silo::sim {
namespace {
using testing::make_engine;

std::string run_error(Engine& e, int steps) {
  try {
    e.step(steps);
  } catch (const SimError& err) {
    return err.what();
  }
  return "";
}

TEST(RunChecks, NonFiniteVelocityIsReportedWithStepAndTag) {
  // A state that turns non-finite during the run (here gravity set to NaN live, as a broken GUI input could
  // slider could) stops it at the next check with the step and the particle. (A checkpoint that
  // already holds a NaN is refused when it is loaded: checkpoint_check_test.cpp.)
  Engine e = make_engine(testing::box_config(), {{5, 5, 0.55}, {7, 5, 0.55}});
  e.set_gravity_g(std::numeric_limits<double>::quiet_NaN());
  const std::string m = run_error(e, 100);
  EXPECT_NE(m.find("step 50"), std::string::npos) << m;
  EXPECT_NE(m.find("particle 0 has a non-finite state"), std::string::npos) << m;
}

TEST(RunChecks, AParticleThroughTheClosedFloorIsNotAnExit) {
  // Gravity set to infinity live: the grains jump below the exit plane within one step, between two
  // state checks. They used to be removed as exits (a discharge with the plug closed); the removal now
  // stops the run with the particle and says how it left.
  Engine e = make_engine(testing::box_config(), {{5, 5, 0.55}, {7, 5, 0.55}});
  e.set_gravity_g(std::numeric_limits<double>::infinity());
  const std::string m = run_error(e, 100);
  EXPECT_NE(m.find("left the silo through the floor with the plug closed"), std::string::npos) << m;
  EXPECT_TRUE(e.exits().empty());
}

TEST(RunChecks, ACheckpointHoldingANaNIsRefusedWithTheTag) {
  try {
    make_engine(testing::box_config(), {{5, 5, 0.55}, {7, 5, 0.55, std::nan(""), 0, 0}});
    ADD_FAILURE() << "a NaN velocity was accepted";
  } catch (const SimError& e) {
    EXPECT_NE(std::string(e.what()).find("particle tag 1 has a non-finite value"), std::string::npos) << e.what();
  }
}

TEST(RunChecks, ParticleThroughAWallIsReported) {
  // Moving at 300 m/s towards the wall x = 0 from 0.6 m away, so soft (E = 1000 Pa) that the Hertz
  // force hardly slows it: at the first check (step 50, 1.5 m further) its centre is ~0.9 m behind the
  // wall, beyond the 0.9 R the model's range allows, and the check reports it outside.
  SimConfig c = testing::box_config();
  c.youngs_modulus_pa = 1000;
  Engine e = make_engine(c, {{0.6, 5, 0.55, -300}});
  const std::string m = run_error(e, 200);
  EXPECT_NE(m.find("step 50 "), std::string::npos) << m;
  EXPECT_NE(m.find("particle 0 left the silo through a wall (left)"), std::string::npos) << m;
}

TEST(RunChecks, ParticleInTheOutletIsNotAnEscape) {
  Engine e = make_engine(testing::box_config(), {{10, -0.3, 0.55, 0, -1}}, /*outlet_open=*/true);
  EXPECT_EQ(run_error(e, 100), "");
}

TEST(RunChecks, APairPressedBeyondOneRadiusRunsOnWithTheWarning) {
  // Centres 0.4 m apart: delta/R = 1.2, far outside Hertz's validity but inside the model's range
  // (the paper's G = 10 g, E = 1e4 corner settles to 1.17). So soft (E = 100 Pa) that the pair is
  // still that deep at the check of step 50, it runs on with the warning and pushes apart.
  SimConfig c = testing::box_config();
  c.youngs_modulus_pa = 100;
  Engine e = make_engine(c, {{9.8, 10, 0.55}, {10.2, 10, 0.55}});
  std::string warning;
  e.on_warning = [&](const std::string& w) { warning = w; };
  EXPECT_EQ(run_error(e, 50), "");
  EXPECT_GT(e.max_overlap_seen(), 1.15);
  EXPECT_NE(warning.find("max overlap delta/R = 1.1"), std::string::npos) << warning;
  EXPECT_EQ(run_error(e, 20000), "");
  const auto s = e.snapshot();
  EXPECT_GT(s.x[1] - s.x[0], 1.0);  // apart
}

TEST(RunChecks, SpheresPassingThroughEachOtherStopTheRun) {
  // Just touching and closing at 196 m/s (E = 100 Pa: the force hardly slows them): at the check of
  // step 50 their centres are ~0.02 m apart, within a twentieth of a diameter (delta/R >= 1.9), and
  // the run stops with the step and both particles.
  SimConfig c = testing::box_config();
  c.youngs_modulus_pa = 100;
  Engine e = make_engine(c, {{9.5, 10, 0.55, 98}, {10.5, 10, 0.55, -98}});
  const std::string m = run_error(e, 200);
  EXPECT_NE(m.find("step 50 "), std::string::npos) << m;
  EXPECT_NE(m.find("particle 0 overlaps particle 1 by delta/R = "), std::string::npos) << m;
  EXPECT_NE(m.find("centres within a twentieth of a diameter"), std::string::npos) << m;
  EXPECT_GE(std::stod(m.substr(m.find("delta/R = ") + 10)), 1.9) << m;
}

}  // namespace
}  // namespace silo::sim
