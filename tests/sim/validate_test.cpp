// Bad input is refused before anything runs, with the key, the value and the allowed range.
#include <gtest/gtest.h>

#include <limits>

#include "sim/validate.h"

namespace silo::sim {
namespace {

std::string issues_of(const SimConfig& c) {
  try {
    throw_if_invalid(c);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Validate, DefaultSceneIsValid) { EXPECT_EQ(issues_of(SimConfig{}), ""); }

TEST(Validate, NonPositiveModulus) {
  SimConfig c;
  c.youngs_modulus_pa = -5;
  const std::string m = issues_of(c);
  EXPECT_NE(m.find("particles.youngs_modulus_pa = -5: must be > 0 Pa"), std::string::npos) << m;
  c.youngs_modulus_pa = 0;
  EXPECT_NE(issues_of(c).find("particles.youngs_modulus_pa = 0"), std::string::npos);
}

TEST(Validate, OutletWiderThanSilo) {
  SimConfig c;
  c.outlet_width_m = 70;
  const std::string m = issues_of(c);
  EXPECT_NE(m.find("silo.outlet_width_m = 70: must be > 0 and narrower than the silo (silo.width_m = 63.1 m)"),
            std::string::npos) << m;
}

TEST(Validate, MoreParticlesThanFit) {
  SimConfig c;
  c.count = 60000;  // a hexagonal packing of 63.1 x 700 m holds ~49,000
  const std::string m = issues_of(c);
  EXPECT_NE(m.find("particles.count = 60000: more particles than fit: at most"), std::string::npos) << m;
}

TEST(Validate, HugeSilosDoNotOverflowTheCount) {
  // W = 1e6 m, H = 1e4 m holds ~6e9 lattice sites: more than an int (it reported "at most -1786870108
  // fit"); 100 spheres fit, and 1e9 of them are not refused for want of room.
  SimConfig c;
  c.width_m = 1e6;
  c.height_m = 1e4;
  c.count = 100;
  const std::string m = issues_of(c);
  EXPECT_EQ(m.find("more particles than fit"), std::string::npos) << m;
  EXPECT_EQ(max_particles_that_fit(c), std::numeric_limits<int>::max());
}

TEST(Validate, ASiloNarrowerThanOneColumnIsRefusedAsSuch) {
  // 1.01 d passed the width check and then failed as "at most 0 fit".
  SimConfig c;
  c.width_m = 1.01;
  c.outlet_width_m = 0.5;
  const std::string m = issues_of(c);
  EXPECT_NE(m.find("silo.width_m = 1.01: must be at least 1.02 particle diameters"), std::string::npos) << m;
}

TEST(Validate, TimeStepBeyondStabilityLimitNamesTheLimit) {
  // E = 1e7: G_s = 1e7 / (2 * 9/7) = 3.8889e6 Pa; t_R = pi 0.5 sqrt(1/G_s) / (0.1631 * 2/7 + 0.8766)
  // = 7.965e-4 / 0.92320 = 8.628e-4 s; the limit 0.2 t_R = 1.7255e-4 s. 1e-4 passes, 2e-4 does not.
  SimConfig c;
  c.youngs_modulus_pa = 1e7;
  EXPECT_EQ(issues_of(c), "");
  c.dt_s = 2e-4;
  const std::string m = issues_of(c);
  EXPECT_NE(m.find("time.dt_s = 0.0002: must be > 0 and at most the stability limit 0.00017"), std::string::npos) << m;
}

TEST(Validate, MixedPrecisionIsAccepted) {
  SimConfig c;
  c.precision = Precision::Mixed;
  EXPECT_TRUE(validate(c).empty()) << issues_of(c);
}

TEST(Validate, SeveralProblemsAreAllReported) {
  SimConfig c;
  c.friction = -1;
  c.restitution = 1.5;
  const std::string m = issues_of(c);
  EXPECT_NE(m.find("particles.friction"), std::string::npos);
  EXPECT_NE(m.find("particles.restitution = 1.5"), std::string::npos);
}

}  // namespace
}  // namespace silo::sim
