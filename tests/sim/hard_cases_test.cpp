// The hard cases of PHYSICS.md at 20 g: the softest particles (E = 1e4, overlaps far beyond
// Hertz's validity) and the stiffest (E = 1e7, dt = 1e-4 near the stability limit). They must stay
// finite, keep every particle inside, say how deep the overlaps got, and warn where Hertz is invalid.
#include <gtest/gtest.h>

#include "sim_test_helpers.h"

namespace silo::sim {
namespace {

struct HardResult {
  double max_overlap;
  std::vector<std::string> warnings;
  std::size_t exits;
};

HardResult run_hard_case(double E) {
  SimConfig c = testing::small_silo_config();
  // 110 particles: ~10 rows, so the static load at the bottom is what the paper's silo carries
  // there once its walls take most of the weight (delta/R ~ 0.5 at E = 1e4); many more rows in
  // this narrow silo would press centres closer than R, which the engine refuses (SimError).
  c.count = 110;
  c.gravity_g = 20;
  c.youngs_modulus_pa = E;
  c.settle_max_time_s = 0.5;
  Engine e(c);
  HardResult r{};
  e.on_warning = [&](const std::string& w) { r.warnings.push_back(w); };
  settle(e);
  open_and_reset(e);
  e.step(2000);  // throws SimError on NaN, escape or overlap beyond range
  const Snapshot s = e.snapshot();
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    EXPECT_TRUE(std::isfinite(s.x[i]) && std::isfinite(s.vy[i]));
    EXPECT_GE(s.x[i], 0.0);
    EXPECT_LE(s.x[i], c.width_m);
  }
  r.max_overlap = e.max_overlap_seen();
  r.exits = e.exits().size();
  return r;
}

TEST(HardCases, SoftestAtTwentyG) {
  const HardResult r = run_hard_case(1e4);
  // Gamma = rho G d / E = 196/1e4 ~ 0.02. A bottom contact of a 10-row hexagonal column carries
  // ~10 m g / (2 cos 30) = 593 N; Hertz F = k_n sqrt(R*) delta^(3/2) with k_n = 7259, R* = 0.25 gives
  // delta = (593 / 3630)^(2/3) = 0.30 m, delta/R ~ 0.6: far beyond Hertz's validity, within the range.
  std::printf("E = 1e4 Pa, G = 20 g: max delta/R = %.3f, %zu discharged\n", r.max_overlap, r.exits);
  EXPECT_GT(r.max_overlap, 0.1);
  EXPECT_LT(r.max_overlap, 1.0);
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings[0].find("outside its validity"), std::string::npos);
  EXPECT_GT(r.exits, 0u);
}

TEST(HardCases, StiffestAtTwentyG) {
  const HardResult r = run_hard_case(1e7);
  std::printf("E = 1e7 Pa, G = 20 g: max delta/R = %.4f, %zu discharged\n", r.max_overlap, r.exits);
  EXPECT_LT(r.max_overlap, 0.1);
  EXPECT_TRUE(r.warnings.empty());
  EXPECT_GT(r.exits, 0u);
}

}  // namespace
}  // namespace silo::sim
