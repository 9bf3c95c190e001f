// The scales at which the two global speed estimators read the flow waves (issue 11).
//
// Inside the flowing column two things are not the waves a person reads, and the flow-wave
// configuration (run_wave_config.cpp) sets each estimator's scale against one of them:
//  - neighbouring bins move together at zero lag (grains in contact, clusters a few d across): the
//    lag correlation's chain must start beyond that, at 4 bins;
//  - finer structure runs through the dark bands faster than they rise and fades within tens of bins:
//    the slant stack's lines must be long against it, 96 bins.
// Each test builds such a field on its own (the estimators read a normalised field, so the amplitudes
// are in units of the noise) and checks the estimator at the flow waves' scale finds the waves' speed,
// and at the old scale does not: the test can fail both ways.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "analysis/column_ring.h"
#include "analysis/lag_correlation.h"
#include "analysis/slant_stack.h"

using namespace silo::analysis;

namespace {

// A Gaussian bump of σ = 2 bins at height y_f, sampled at bin j.
double bump(double j, double y_f) { return std::exp(-(j - y_f) * (j - y_f) / 8.0); }

// Feeds columns made by `column(k, out)` to an estimator that has add(ring, weight).
template <class Estimator, class Make>
void feed(Estimator& e, std::size_t n_bins, std::size_t history, int n_columns, Make column) {
  ColumnRing ring(history, n_bins), weight(history, n_bins);
  std::vector<double> z(n_bins), ones(n_bins, 1.0);
  for (int k = 0; k < n_columns; ++k) {
    column(k, z);
    ring.push(z);
    weight.push(ones);
    e.add(ring, weight);
  }
}

}  // namespace

TEST(EstimatorScales, LagChainStartsBeyondBinsThatMoveTogether) {
  // 160 bins; a train of fronts rising at u = 0.5 bins/sample, one every 40 samples, amplitude 1; plus
  // "clusters": each sample, every run of 3 neighbouring bins shares one random value of σ = 2 (white
  // in time), and white noise of σ = 0.5. Bins 1 or 2 apart then correlate most at lag 0; 4 apart, not
  // at all. Started at 4 bins the chain finds u within 3 %; started at 1 it is misled (off by more than
  // 20 %, or no lag at all).
  constexpr std::size_t kBins = 160;
  constexpr double kU = 0.5;
  auto make = [](unsigned seed) {
    return [rng = std::mt19937_64(seed), normal = std::normal_distribution<double>(0.0, 1.0)](int k, std::vector<double>& z) mutable {
      for (std::size_t j = 0; j < z.size(); j += 3) {
        const double cluster = 2.0 * normal(rng);
        for (std::size_t i = j; i < std::min(z.size(), j + 3); ++i) z[i] = cluster;
      }
      for (std::size_t j = 0; j < z.size(); ++j) {
        double wave = 0;
        for (int birth = -400; birth <= k; birth += 40) wave += bump(static_cast<double>(j), kU * (k - birth));
        z[j] += wave + 0.5 * normal(rng);
      }
    };
  };
  LagCorrelation from4(kBins, 4, 128, 4), from1(kBins, 4, 128, 1);
  feed(from4, kBins, from4.history_needed() + 1, 4000, make(7));
  feed(from1, kBins, from1.history_needed() + 1, 4000, make(7));
  const Measured u4 = from4.estimate_bins_per_sample();
  ASSERT_TRUE(u4.resolved) << u4.reason;
  EXPECT_NEAR(u4.value / kU, 1.0, 0.03) << "from 4 bins: " << u4.value;
  const Measured u1 = from1.estimate_bins_per_sample();
  if (u1.resolved) EXPECT_GT(std::abs(u1.value / kU - 1.0), 0.2) << "from 1 bin: " << u1.value;
}

TEST(EstimatorScales, LongStackLinesFollowThePersistentTracesNotFasterFragments) {
  // 192 bins; persistent fronts rising at u1 = 0.4 bins/sample through the whole column, one every 60
  // samples, amplitude 1; fragments rising faster, u2 = 0.56 (1.4 u1), that live over 30 bins only, with
  // amplitude 2.25, one born every 12 samples at a random height; white noise σ = 1. A persistent front
  // adds up over the whole line and a fragment over 30 bins of it, so doubling the line doubles the
  // former's share of the stack's energy: lines of 96 bins find u1 within 3 % (their peak at u1 is 1.24
  // times the one at u2), lines of 48 bins the fragments, within 10 % of u2 (1.07 times).
  constexpr std::size_t kBins = 192;
  constexpr double kU1 = 0.4, kU2 = 0.56;
  struct Fragment {
    int birth;
    double y0;
  };
  std::vector<Fragment> fragments;
  std::mt19937_64 frag_rng(3);
  std::uniform_real_distribution<double> height(0.0, kBins - 30.0);
  constexpr int kColumns = 3000;
  for (int b = -200; b < kColumns; b += 12) fragments.push_back({b, height(frag_rng)});
  // Fragments are born every 12 samples from −200 and live 30 / u2 < 60 samples.
  auto first_alive = [&](int k) { return static_cast<std::size_t>(std::max(0, (k - 60 + 200) / 12)); };
  auto make = [&](unsigned seed) {
    return [&, rng = std::mt19937_64(seed), normal = std::normal_distribution<double>(0.0, 1.0)](int k, std::vector<double>& z) mutable {
      for (std::size_t j = 0; j < z.size(); ++j) {
        const double y = static_cast<double>(j);
        double v = 0;
        for (int birth = -600; birth <= k; birth += 60) v += bump(y, kU1 * (k - birth));
        for (std::size_t i = first_alive(k); i < fragments.size(); ++i) {
          const Fragment& f = fragments[i];
          if (f.birth > k) break;
          const double yf = f.y0 + kU2 * (k - f.birth);
          if (yf <= f.y0 + 30) v += 2.25 * bump(y, yf);
        }
        z[j] = v;
      }
      // The estimators read a zero-mean anomaly: remove the column's mean (what every line would pick up).
      double mean = 0;
      for (double x : z) mean += x;
      mean /= static_cast<double>(z.size());
      for (double& x : z) x += normal(rng) - mean;
    };
  };
  SlantStack long_lines(kBins, 96, 0.05, 6, 1.02), short_lines(kBins, 48, 0.05, 6, 1.02);
  feed(long_lines, kBins, long_lines.history_needed() + 1, kColumns, make(5));
  feed(short_lines, kBins, short_lines.history_needed() + 1, kColumns, make(5));
  const Measured u96 = long_lines.estimate_bins_per_sample(0.1);
  ASSERT_TRUE(u96.resolved) << u96.reason;
  EXPECT_NEAR(u96.value / kU1, 1.0, 0.03) << "96-bin lines: " << u96.value;
  const Measured u48 = short_lines.estimate_bins_per_sample(0.1);
  ASSERT_TRUE(u48.resolved) << u48.reason;
  EXPECT_NEAR(u48.value / kU2, 1.0, 0.10) << "48-bin lines: " << u48.value;
}
