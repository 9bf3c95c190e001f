// The replica statistics of app/replicas.h on hand-computed numbers: mean, spread, standard error,
// χ²/dof about the inverse-variance weighted mean, its p-value and the 95 % verdict.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "app/replicas.h"

namespace {

using silo::app::ReplicaValue;
using silo::app::replica_stats;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(ReplicaStats, Chi2UpperTailClosedForms) {
  // dof 2: Q = exp(-x/2); dof 4: exp(-x/2) (1 + x/2); dof 1: erfc(sqrt(x/2)). Both branches (series, fraction).
  for (double x : {0.3, 2.0, 5.0, 20.0}) {
    EXPECT_NEAR(silo::app::chi2_upper_tail(x, 2), std::exp(-x / 2), 1e-12) << x;
    EXPECT_NEAR(silo::app::chi2_upper_tail(x, 4), std::exp(-x / 2) * (1 + x / 2), 1e-12) << x;
    EXPECT_NEAR(silo::app::chi2_upper_tail(x, 1), std::erfc(std::sqrt(x / 2)), 1e-12) << x;
  }
  // The 95 % quantiles of the tables.
  EXPECT_NEAR(silo::app::chi2_quantile_upper(0.05, 1), 3.841459, 1e-5);
  EXPECT_NEAR(silo::app::chi2_quantile_upper(0.05, 2), 5.991465, 1e-5);
  EXPECT_NEAR(silo::app::chi2_quantile_upper(0.05, 9), 16.918978, 1e-5);
}

TEST(ReplicaStats, ErrorsCoverTheScatter) {
  // 1, 2, 3 ± 1: mean 2, spread 1, sem 1/sqrt(3); χ² = 1 + 0 + 1 = 2 for 2 dof, p = e^-1.
  const auto s = replica_stats({{1, 1, ""}, {2, 1, ""}, {3, 1, ""}});
  EXPECT_EQ(s.n, 3);
  EXPECT_DOUBLE_EQ(s.mean, 2);
  EXPECT_DOUBLE_EQ(s.spread, 1);
  EXPECT_NEAR(s.sem, 1 / std::sqrt(3.0), 1e-15);
  ASSERT_TRUE(s.chi2_valid);
  EXPECT_DOUBLE_EQ(s.weighted_mean, 2);
  EXPECT_DOUBLE_EQ(s.chi2, 2);
  EXPECT_EQ(s.dof, 2);
  EXPECT_DOUBLE_EQ(s.chi2_per_dof, 1);
  EXPECT_NEAR(s.p_value, std::exp(-1.0), 1e-12);
  EXPECT_NEAR(s.chi2_per_dof_95, 5.991465 / 2, 1e-5);
  EXPECT_TRUE(s.errors_cover);
  EXPECT_DOUBLE_EQ(s.error_factor, 1);
  EXPECT_EQ(s.verdict.rfind("errors cover the scatter", 0), 0u) << s.verdict;
}

TEST(ReplicaStats, ErrorsThatDoNotCoverSayByWhatFactor) {
  // 10 and 14 ± 1: χ² = 4 + 4 = 8 for 1 dof (p = erfc(2) = 0.0047), the scatter sqrt(8) = 2.83 times the errors.
  const auto s = replica_stats({{10, 1, ""}, {14, 1, ""}});
  EXPECT_DOUBLE_EQ(s.mean, 12);
  EXPECT_NEAR(s.spread, std::sqrt(8.0), 1e-12);
  EXPECT_NEAR(s.sem, 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.chi2, 8);
  EXPECT_NEAR(s.p_value, std::erfc(2.0), 1e-12);
  EXPECT_FALSE(s.errors_cover);
  EXPECT_NEAR(s.error_factor, std::sqrt(8.0), 1e-12);
  EXPECT_NE(s.verdict.find("does NOT cover"), std::string::npos) << s.verdict;
  EXPECT_NE(s.verdict.find("2.8 times"), std::string::npos) << s.verdict;
}

TEST(ReplicaStats, UnequalErrorsUseTheWeightedMean) {
  // 1 ± 1 and 4 ± 2: weights 1 and 1/4, x_w = (1 + 1) / 1.25 = 1.6; χ² = 0.6² + (2.4 / 2)² = 1.8.
  const auto s = replica_stats({{1, 1, ""}, {4, 2, ""}});
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_NEAR(s.weighted_mean, 1.6, 1e-12);
  EXPECT_NEAR(s.chi2, 1.8, 1e-12);
  EXPECT_NEAR(s.p_value, std::erfc(std::sqrt(0.9)), 1e-12);
  EXPECT_TRUE(s.errors_cover);
  EXPECT_DOUBLE_EQ(s.mean_reported_error, 1.5);
}

TEST(ReplicaStats, UnresolvedAndErrorlessValues) {
  // An unresolved replica does not count; a value without an error leaves χ² undefined, the spread stays.
  const auto a = replica_stats({{1, 1, ""}, {kNaN, kNaN, "estimators disagree"}, {3, 1, ""}});
  EXPECT_EQ(a.n, 2);
  EXPECT_DOUBLE_EQ(a.mean, 2);
  EXPECT_DOUBLE_EQ(a.chi2, 2);
  EXPECT_EQ(a.dof, 1);
  const auto b = replica_stats({{0.60, kNaN, ""}, {0.62, kNaN, ""}});
  EXPECT_FALSE(b.chi2_valid);
  EXPECT_NEAR(b.spread, std::sqrt(0.0002), 1e-12);
  EXPECT_FALSE(b.chi2_reason.empty());
  const auto c = replica_stats({{5, 1, ""}});
  EXPECT_EQ(c.n, 1);
  EXPECT_TRUE(std::isnan(c.spread));
  EXPECT_FALSE(c.chi2_valid);
  const auto d = replica_stats({{kNaN, kNaN, "no fronts"}});
  EXPECT_EQ(d.n, 0);
  EXPECT_TRUE(std::isnan(d.mean));
}

}  // namespace
