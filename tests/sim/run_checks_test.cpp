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
  // Moving at 200 m/s towards the wall x = 0 from 0.6 m away: dt v = 0.02 m per step, the Hertz
  // force cannot stop it within the overlap range, and the check catches it outside.
  SimConfig c = testing::box_config();
  Engine e = make_engine(c, {{0.6, 5, 0.55, -200}});
  const std::string m = run_error(e, 200);
  EXPECT_NE(m.find("particle 0"), std::string::npos) << m;
  EXPECT_TRUE(m.find("left the silo through a wall") != std::string::npos ||
              m.find("beyond the contact model's range") != std::string::npos) << m;
}

TEST(RunChecks, ParticleInTheOutletIsNotAnEscape) {
  Engine e = make_engine(testing::box_config(), {{10, -0.3, 0.55, 0, -1}}, /*outlet_open=*/true);
  EXPECT_EQ(run_error(e, 100), "");
}

}  // namespace
}  // namespace silo::sim
