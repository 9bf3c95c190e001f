// The settle protocol (sim/protocol.h): a settle that ends at its cap says so; a settle that
// converges at the full drag is untouched by the low-drag extension; a soft silo whose grains fall
// at the drag-limited speed G g / c converges in the extension.
#include <gtest/gtest.h>

#include "sim/protocol.h"
#include "sim/time_step.h"
#include "sim_test_helpers.h"

namespace silo::sim {
namespace {

SimConfig capped_config() {
  SimConfig c = testing::small_silo_config();
  c.count = 200;
  c.height_m = 60;
  c.settle_max_time_s = 0.05;  // far too short: the lattice has barely started to load its contacts
  c.settle_ke_per_particle_j = 1e-9;
  return c;
}

TEST(Settle, AtItsCapReportsNotConverged) {
  SimConfig c = capped_config();
  c.settle_extension = 0;
  Engine e(c);
  const SettleResult r = settle(e);
  EXPECT_FALSE(r.converged);
  EXPECT_FALSE(r.extended);
  EXPECT_EQ(r.settle_steps, 500);
  EXPECT_NEAR(r.settle_time_s, 0.05, 1e-12);
  EXPECT_GT(r.ke_per_particle_j, c.settle_ke_per_particle_j);
}

TEST(Settle, ExtensionRunsOnlyPastTheCapAndStillReportsFailure) {
  SimConfig c = capped_config();
  c.settle_extension = 1;
  Engine e(c);
  const SettleResult r = settle(e);
  EXPECT_FALSE(r.converged);
  EXPECT_TRUE(r.extended);
  EXPECT_EQ(r.settle_steps, 1000);  // the cap, then as long again
  EXPECT_GT(r.ke_per_particle_j, c.settle_ke_per_particle_j);
}

// A settle that converges within its cap is the settle of before the extension existed, bit for bit.
TEST(Settle, ConvergingSettleIsUnchangedByTheExtension) {
  SimConfig c = testing::small_silo_config();
  c.count = 200;
  c.height_m = 60;
  c.settle_max_time_s = 10;
  std::uint64_t hash[2];
  std::int64_t steps[2];
  for (int k = 0; k < 2; ++k) {
    c.settle_extension = k;
    Engine e(c);
    const SettleResult r = settle(e);
    ASSERT_TRUE(r.converged);
    EXPECT_FALSE(r.extended);
    hash[k] = e.state_hash();
    steps[k] = r.settle_steps;
  }
  EXPECT_EQ(hash[0], hash[1]);
  EXPECT_EQ(steps[0], steps[1]);
}

// E = 1e4, the paper's random start: the grains fall at the drag-limited G g / c = 4.9 m/s and do not
// land before the cap; with a quarter of the drag they do, and the packing comes to rest.
TEST(Settle, SoftRandomStartConvergesInTheExtension) {
  SimConfig c = testing::small_silo_config();
  c.count = 150;
  c.width_m = 10;
  c.height_m = 50;
  c.youngs_modulus_pa = 1e4;
  c.init = InitMethod::Random;
  c.init_speed_m_per_s = 1.0;
  c.dt_rule = TimeStepRule::Contact;
  apply_time_step_rule(c);
  c.settle_max_time_s = 6;
  c.settle_ke_per_particle_j = 1e-5;
  c.settle_extension = 0;
  {
    Engine e(c);
    const SettleResult r = settle(e);
    EXPECT_FALSE(r.converged) << "KE " << r.ke_per_particle_j;
  }
  c.settle_extension = 1;
  Engine e(c);
  const SettleResult r = settle(e);
  EXPECT_TRUE(r.converged) << "KE " << r.ke_per_particle_j << " after " << r.settle_time_s << " s";
  EXPECT_TRUE(r.extended);
  EXPECT_LT(r.ke_per_particle_j, c.settle_ke_per_particle_j);
  EXPECT_LT(e.max_overlap_seen(), 0.9);
}

}  // namespace
}  // namespace silo::sim
