// SpacetimeSampler: binning, exact sphere-slice volumes, order independence, bounded memory.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "analysis/spacetime.h"

using silo::analysis::Column;
using silo::analysis::recommended_sample_interval_s;
using silo::analysis::SpacetimeField;
using silo::analysis::SpacetimeSampler;

namespace {
// Silo 10 m high, bins of 1 m, width 2 m, depth 1.1 m: bin volume V = 2 × 1 × 1.1 = 2.2 m³.
constexpr double kBinVolume = 2.2;
SpacetimeSampler small_sampler(std::size_t window = 4096) { return SpacetimeSampler(10.0, 1.0, 2.0, 1.1, window); }
double sphere_volume(double r) { return 4.0 / 3.0 * M_PI * r * r * r; }
}  // namespace

TEST(SpacetimeSampler, SphereInsideOneBin) {
  // A sphere of radius 0.5 centred at y = 0.5 fills bin 0 only: φ0 = (4/3)π 0.5³ / 2.2 = 0.5236 / 2.2.
  auto s = small_sampler();
  const std::vector<double> y{0.5}, vy{-1.25}, r{0.5};
  s.sample(0.0, y, vy, r);
  const Column& c = s.window().back();
  EXPECT_NEAR(c.phi[0], sphere_volume(0.5) / kBinVolume, 1e-9);
  EXPECT_NEAR(c.phi[1], 0.0, 1e-12);
  EXPECT_NEAR(c.vy_m_per_s[0], -1.25, 1e-9);
  EXPECT_EQ(c.count[0], 1);
  EXPECT_TRUE(std::isnan(c.vy_m_per_s[1]));  // empty bin
}

TEST(SpacetimeSampler, SphereSplitByBinPlaneGivesHalves) {
  // Centre exactly on the plane y = 1: each bin holds a hemisphere, (2/3)π r³; the velocity goes to the
  // bin that holds the centre, [1, 2) = bin 1.
  auto s = small_sampler();
  const std::vector<double> y{1.0}, vy{2.0}, r{0.5};
  s.sample(0.0, y, vy, r);
  const Column& c = s.window().back();
  EXPECT_NEAR(c.phi[0], 0.5 * sphere_volume(0.5) / kBinVolume, 1e-9);
  EXPECT_NEAR(c.phi[1], 0.5 * sphere_volume(0.5) / kBinVolume, 1e-9);
  EXPECT_EQ(c.count[0], 0);
  EXPECT_EQ(c.count[1], 1);
}

TEST(SpacetimeSampler, SphericalCapVolume) {
  // Centre y = 0.8, r = 0.5: the part above y = 1 is a cap of height h = 0.3,
  // V_cap = π h² (3r − h) / 3 = π · 0.09 · 1.2 / 3 = 0.036 π.
  auto s = small_sampler();
  const std::vector<double> y{0.8}, vy{0.0}, r{0.5};
  s.sample(0.0, y, vy, r);
  const Column& c = s.window().back();
  const double cap = 0.036 * M_PI;
  EXPECT_NEAR(c.phi[1], cap / kBinVolume, 1e-9);
  EXPECT_NEAR(c.phi[0], (sphere_volume(0.5) - cap) / kBinVolume, 1e-9);
}

TEST(SpacetimeSampler, FineBinsConserveSphereVolume) {
  // Bins of 0.25 m: a sphere of radius 0.5 at y = 2.3 spans five bins; Σ φ_j V_j = (4/3)π r³
  // with V_j = 2 × 0.25 × 1.1 = 0.55 m³ (to the fixed-point resolution, 2^-40 bin volumes per slice).
  SpacetimeSampler s(10.0, 0.25, 2.0, 1.1);
  const std::vector<double> y{2.3}, vy{0.0}, r{0.5};
  s.sample(0.0, y, vy, r);
  const Column& c = s.window().back();
  const double total = std::accumulate(c.phi.begin(), c.phi.end(), 0.0) * 0.55;
  EXPECT_NEAR(total, sphere_volume(0.5), 1e-9);
  EXPECT_EQ(std::count_if(c.phi.begin(), c.phi.end(), [](double p) { return p > 0; }), 5);
}

TEST(SpacetimeSampler, MeanVelocityPerBin) {
  // Three particles in bin 3 with vy = 1, 2, 4 m/s: mean 7/3 m/s.
  auto s = small_sampler();
  const std::vector<double> y{3.1, 3.5, 3.9}, vy{1.0, 2.0, 4.0}, r{0.1, 0.1, 0.1};
  s.sample(0.5, y, vy, r);
  const Column& c = s.window().back();
  EXPECT_DOUBLE_EQ(c.time_s, 0.5);
  EXPECT_NEAR(c.vy_m_per_s[3], 7.0 / 3.0, 1e-9);
  EXPECT_EQ(c.count[3], 3);
}

TEST(SpacetimeSampler, ColumnDoesNotDependOnParticleOrder) {
  // Fixed-point sums are exact integers, so any permutation of the particles gives bit-identical columns.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> uy(0.0, 10.0), uv(-5.0, 5.0), ur(0.4, 0.6);
  std::vector<double> y(2000), vy(2000), r(2000);
  for (std::size_t i = 0; i < y.size(); ++i) y[i] = uy(rng), vy[i] = uv(rng), r[i] = ur(rng);
  auto a = small_sampler(), b = small_sampler();
  a.sample(0.0, y, vy, r);
  std::vector<std::size_t> perm(y.size());
  std::iota(perm.begin(), perm.end(), 0);
  std::shuffle(perm.begin(), perm.end(), rng);
  std::vector<double> y2, vy2, r2;
  for (std::size_t i : perm) y2.push_back(y[i]), vy2.push_back(vy[i]), r2.push_back(r[i]);
  b.sample(0.0, y2, vy2, r2);
  const Column &ca = a.window().back(), &cb = b.window().back();
  for (std::size_t j = 0; j < ca.phi.size(); ++j) {
    EXPECT_EQ(ca.phi[j], cb.phi[j]) << j;
    EXPECT_EQ(ca.vy_m_per_s[j], cb.vy_m_per_s[j]) << j;
    EXPECT_EQ(ca.count[j], cb.count[j]) << j;
  }
}

TEST(SpacetimeSampler, WindowIsBoundedAndNewColumnsAreHandedOutOnce) {
  // Window of 5 columns, 12 samples: the window keeps times 7..11, take_new_columns returns all 12
  // once and then nothing.
  auto s = small_sampler(5);
  const std::vector<double> y{0.5}, vy{0.0}, r{0.5};
  for (int k = 0; k < 12; ++k) s.sample(k, y, vy, r);
  ASSERT_EQ(s.window().size(), 5u);
  EXPECT_DOUBLE_EQ(s.window().front().time_s, 7.0);
  EXPECT_DOUBLE_EQ(s.window().back().time_s, 11.0);
  EXPECT_EQ(s.take_new_columns().size(), 12u);
  EXPECT_TRUE(s.take_new_columns().empty());
  const SpacetimeField f = s.window_field();
  EXPECT_EQ(f.n_times(), 5u);
  EXPECT_EQ(f.n_heights(), 10u);
  EXPECT_EQ(f.phi.size(), 50u);
}

TEST(SpacetimeSampler, RecommendedIntervalLetsC0AdvanceTwoBins) {
  // interval = 2 bins · 1 m / c0, floored to whole steps of 1e-4 s:
  //   c0 = 316.2 m/s → 6.325e-3 s → 63 steps = 6.3e-3 s;  c0 = 3162 m/s → 6.325e-4 s → 6 steps = 6e-4 s;
  //   a front so fast that the ideal interval is below one step gets one step.
  EXPECT_NEAR(recommended_sample_interval_s(316.2, 1.0, 1e-4), 6.3e-3, 1e-12);
  EXPECT_NEAR(recommended_sample_interval_s(3162.0, 1.0, 1e-4), 6e-4, 1e-12);
  EXPECT_NEAR(recommended_sample_interval_s(1e6, 1.0, 1e-4), 1e-4, 1e-15);
  // The front advances at most 2 bins per sample at the recommended interval.
  EXPECT_LE(3162.0 * recommended_sample_interval_s(3162.0, 1.0, 1e-4), 2.0);
}

// average_in_time: block means per bin over the finite values, the block's mean time, a trailing
// partial block dropped, NaN where a bin is empty for the whole block.
TEST(AverageInTime, BlockMeansSkipEmptySamples) {
  SpacetimeField f;
  f.height_m = {0.5, 1.5};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // 5 samples: t = 0..4; bin 0 = t, bin 1 = NaN except at t = 1 (value 10).
  for (int k = 0; k < 5; ++k) {
    f.time_s.push_back(k);
    f.vy_m_per_s.push_back(k);
    f.vy_m_per_s.push_back(k == 1 ? 10.0 : nan);
  }
  const SpacetimeField a = average_in_time(f, 2);
  ASSERT_EQ(a.n_times(), 2u);
  EXPECT_DOUBLE_EQ(a.time_s[0], 0.5);
  EXPECT_DOUBLE_EQ(a.time_s[1], 2.5);
  EXPECT_DOUBLE_EQ(a.vy(0, 0), 0.5);
  EXPECT_DOUBLE_EQ(a.vy(1, 0), 2.5);
  EXPECT_DOUBLE_EQ(a.vy(0, 1), 10.0);
  EXPECT_TRUE(std::isnan(a.vy(1, 1)));
  EXPECT_TRUE(a.phi.empty());
  EXPECT_EQ(average_in_time(f, 1).n_times(), 5u);
}
