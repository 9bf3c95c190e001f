// Discharge-rate fit, power-law fit and Beverloo fit on synthetic data with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "analysis/discharge.h"
#include "analysis/fits.h"

using namespace silo::analysis;

TEST(FitLine, ExactLine) {
  // y = 2 − 0.5 x exactly: slope −0.5, intercept 2, zero residual.
  const std::vector<double> x{0, 1, 2, 3, 4}, y{2, 1.5, 1, 0.5, 0};
  const LineFit f = fit_line(x, y);
  ASSERT_TRUE(f.valid);
  EXPECT_NEAR(f.slope, -0.5, 1e-12);
  EXPECT_NEAR(f.intercept, 2.0, 1e-12);
  EXPECT_NEAR(f.slope_err, 0.0, 1e-9);
}

TEST(Discharge, RegularStaircaseAfterTransient) {
  // Plug out at t = 1 s. Exits: 10/s for the first 2 s (the transient, t = 1.0 … 2.9), then exactly 50/s
  // from t = 3 to 11 s (401 exits). Skipping 20 % of (11 − 1) = 2 s starts the window at t = 3 and leaves
  // only the steady part: (n − 1)/(t_n − t_1) = 400/8 = 50/s exactly, and
  // the batch-means error is tiny (block counts differ by at most one exit): σ < 1 /s.
  std::vector<double> t;
  for (int i = 0; i < 20; ++i) t.push_back(1.0 + i * 0.1);
  for (int i = 0; i <= 400; ++i) t.push_back(3.0 + i * 0.02);
  const RateFit f = fit_discharge(t, 1.0);
  ASSERT_TRUE(f.valid) << f.reason;
  EXPECT_NEAR(f.fit_start_s, 1.0 + 0.2 * 10.0, 1e-12);
  EXPECT_NEAR(f.rate_per_s, 50.0, 1e-9);
  EXPECT_LT(f.rate_err_per_s, 1.0);
  EXPECT_NEAR(f.slope_rate_per_s, 50.0, 0.1);
}

TEST(Discharge, PoissonExitsGiveSqrtNErrors) {
  // Poisson exits at 100/s for 20 s after opening at 0: after the transient (4 s) N ≈ 1600 in T = 16 s,
  // so σ ≈ sqrt(N)/T = 2.5 /s. The batch-means error must be of that size (within a factor 2) and the
  // rate within 3σ of 100.
  std::mt19937_64 rng(42);
  std::exponential_distribution<double> gap(100.0);
  std::vector<double> t;
  for (double x = gap(rng); x < 20.0; x += gap(rng)) t.push_back(x);
  const RateFit f = fit_discharge(t, 0.0);
  ASSERT_TRUE(f.valid);
  EXPECT_GT(f.rate_err_per_s, 1.25);
  EXPECT_LT(f.rate_err_per_s, 5.0);
  EXPECT_NEAR(f.rate_per_s, 100.0, 3 * 2.5);
}

TEST(Discharge, TooFewExitsIsInvalid) {
  const std::vector<double> t{1.0, 2.0, 3.0};
  const RateFit f = fit_discharge(t, 0.0);
  EXPECT_FALSE(f.valid);
  EXPECT_FALSE(f.reason.empty());
  EXPECT_TRUE(std::isnan(f.rate_per_s));
}

TEST(PowerLaw, ExactExponents) {
  // y = 3 x^{−1} and y = 0.2 x^{1/5} on x = 1e-5 … 1e-2: exponent and prefactor recovered exactly.
  for (const double b : {-1.0, 0.2}) {
    std::vector<double> x, y;
    for (double v = 1e-5; v < 1.1e-2; v *= 2) x.push_back(v), y.push_back((b < 0 ? 3.0 : 0.2) * std::pow(v, b));
    const PowerLawFit p = fit_power_law(x, y);
    ASSERT_TRUE(p.valid);
    EXPECT_NEAR(p.exponent, b, 1e-10);
    EXPECT_NEAR(p.prefactor, b < 0 ? 3.0 : 0.2, 1e-9);
    EXPECT_NEAR(p(1e-3), (b < 0 ? 3.0 : 0.2) * std::pow(1e-3, b), 1e-9);
  }
}

TEST(PowerLaw, NoisyDataGiveAnHonestError) {
  // y = x^{1/6} with 5 % log-normal scatter on 30 points spread over 3 decades: the exponent's standard
  // error is about 0.05 / (sd of ln x · sqrt(30)) ≈ 0.05 / (2.0 · 5.5) ≈ 0.005; the fit must land within
  // 3σ of 1/6 and report σ in [0.002, 0.02].
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 0.05);
  std::vector<double> x, y;
  for (int i = 0; i < 30; ++i) {
    const double v = std::pow(10.0, -4.0 + 3.0 * i / 29.0);
    x.push_back(v);
    y.push_back(std::pow(v, 1.0 / 6.0) * std::exp(noise(rng)));
  }
  const PowerLawFit p = fit_power_law(x, y);
  ASSERT_TRUE(p.valid);
  EXPECT_GT(p.exponent_err, 0.002);
  EXPECT_LT(p.exponent_err, 0.02);
  EXPECT_NEAR(p.exponent, 1.0 / 6.0, 3 * p.exponent_err);
}

TEST(PowerLaw, SkipsNonPositiveAndNeedsThreePoints) {
  const std::vector<double> x{1, 2, -3, 4}, y{1, 0, 2, 3};
  const PowerLawFit p = fit_power_law(x, y);  // only (1,1) and (4,3) are usable
  EXPECT_FALSE(p.valid);
  EXPECT_EQ(p.n, 2);
}

namespace {
std::vector<BeverlooRun> beverloo_runs(double c, double k, double noise, unsigned seed) {
  // G = 1 g and 2 g, D = 6 … 20 d, d = 1 m: W = C sqrt(G) (D − k d)^{3/2}, times (1 + noise·N(0,1)).
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::vector<BeverlooRun> runs;
  for (double g : {9.8, 19.6})
    for (double d_out : {6.0, 9.0, 12.0, 15.0, 20.0}) {
      const double w = c * std::sqrt(g) * std::pow(d_out - k, 1.5);
      runs.push_back({g, d_out, 1.0, w * (1.0 + noise * n01(rng)), noise > 0 ? noise * w : 0.0});
    }
  return runs;
}
}  // namespace

TEST(Beverloo, RecoversCAndKExactly) {
  // Noise-free runs from C = 0.75, k = 1.4: the fit returns them to 1e-8.
  const auto runs = beverloo_runs(0.75, 1.4, 0.0, 1);
  const BeverlooFit f = fit_beverloo(runs);
  ASSERT_TRUE(f.valid) << f.reason;
  EXPECT_NEAR(f.c, 0.75, 1e-8);
  EXPECT_NEAR(f.k, 1.4, 1e-8);
  EXPECT_NEAR(f.predict(9.8, 15.0, 1.0), 0.75 * std::sqrt(9.8) * std::pow(13.6, 1.5), 1e-6);
}

TEST(Beverloo, NoisyRunsWithinTheirErrors) {
  // 2 % scatter with matching error bars: C and k within 3σ of the truth, and χ²_red of order 1.
  const auto runs = beverloo_runs(0.75, 1.4, 0.02, 3);
  const BeverlooFit f = fit_beverloo(runs);
  ASSERT_TRUE(f.valid) << f.reason;
  EXPECT_NEAR(f.c, 0.75, 3 * f.c_err);
  EXPECT_NEAR(f.k, 1.4, 3 * f.k_err);
  EXPECT_GT(f.k_err, 0.0);
  EXPECT_LT(f.chi2_reduced, 4.0);
}

TEST(Beverloo, NeedsTwoOutletWidths) {
  std::vector<BeverlooRun> runs{{9.8, 15, 1, 100, 1}, {19.6, 15, 1, 141, 1}, {4.9, 15, 1, 70, 1}};
  const BeverlooFit f = fit_beverloo(runs);
  EXPECT_FALSE(f.valid);
  EXPECT_FALSE(f.reason.empty());
}
