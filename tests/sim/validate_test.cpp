// Bad input is refused before anything runs, with the key, the value and the allowed range.
#include <gtest/gtest.h>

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
