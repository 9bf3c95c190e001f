// During a run: a non-finite state or a particle outside the silo stops the run with the step,
// the particle's tag and the value.
#include <gtest/gtest.h>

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
  Engine e = make_engine(testing::box_config(), {{5, 5, 0.55}, {7, 5, 0.55, std::nan(""), 0, 0}});
  const std::string m = run_error(e, 100);
  EXPECT_NE(m.find("step 50"), std::string::npos) << m;
  EXPECT_NE(m.find("particle 1 has a non-finite state"), std::string::npos) << m;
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
