// The flow waves' frequency from beams of raw vy along the wave speed (analysis/wave_beam.h), on
// fields with known answers: a flowing column carrying broad bands (the paper's flow pulses) at a known
// period is measured by both estimators; speckle alone, or a record with fewer periods than an estimator
// needs, gives no frequency; decimating the history keeps the answer.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "analysis/wave_beam.h"

using namespace silo::analysis;

namespace {

// A flowing column of n_bins 1 m bins sampled every dt: vy = −2 m/s + speckle σ, with bands (vy dips of
// depth `depth`, a Gaussian of σ = 10 m in height) rising at c from the floor every `period_s` from t = 0.1 s.
struct Column {
  std::vector<double> vy, w;
};
std::vector<Column> flowing_field(int n_bins, int n_times, double dt, double c, double period_s, double depth,
                                  double speckle, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<Column> out(n_times);
  for (int k = 0; k < n_times; ++k) {
    const double t = k * dt;
    out[k].vy.resize(n_bins);
    out[k].w.assign(n_bins, 1.0);
    for (int j = 0; j < n_bins; ++j) {
      const double y = j + 0.5;
      double v = -2.0 + speckle * normal(rng);
      if (period_s > 0)
        for (double tb = 0.1; tb <= t; tb += period_s) {
          const double yf = c * (t - tb);
          if (yf > n_bins + 40) continue;
          v -= depth * std::exp(-(y - yf) * (y - yf) / (2 * 10.0 * 10.0));
        }
      out[k].vy[j] = v;
    }
  }
  return out;
}

BeamFrequency measure(const std::vector<Column>& field, int n_bins, double dt, double c, BeamParams p = {}) {
  BeamHistory h(n_bins, p);
  for (const Column& col : field) h.add(col.vy, col.w);
  return h.measure(c * dt, dt);  // 1 m bins: c·dt bins per sample
}

}  // namespace

TEST(WaveBeam, BandsInTheFlowAreCountedByBothEstimators) {
  // Bands 1.5 m/s deep every 0.8 s at 100 m/s in a 200 m column flowing at 2 m/s with speckle of 1 m/s
  // per bin and sample (larger than the bands), 6 s at 5 ms: passages and autocorrelation give
  // 1/0.8 = 1.25 Hz within 5 %, each error below 10 %, and they agree.
  const int nb = 200, nt = 1200;
  const double dt = 5e-3, c = 100, period = 0.8;
  const BeamFrequency b = measure(flowing_field(nb, nt, dt, c, period, 1.5, 1.0, 7), nb, dt, c);
  EXPECT_EQ(b.reference_heights, 5);  // H = 20 (a tenth of the column): 41-bin beams from the floor
  ASSERT_TRUE(b.passages_hz.resolved) << b.passages_hz.reason;
  ASSERT_TRUE(b.autocorrelation_hz.resolved) << b.autocorrelation_hz.reason;
  for (const Measured* m : {&b.passages_hz, &b.autocorrelation_hz}) {
    EXPECT_NEAR(m->value * period, 1.0, 0.05) << m->value;
    EXPECT_LT(m->error, 0.1 * m->value);
  }
  const Measured f = combine_frequencies(b.passages_hz, b.autocorrelation_hz);
  ASSERT_TRUE(f.resolved) << f.reason;
  EXPECT_NEAR(f.value * period, 1.0, 0.05) << f.value;
}

TEST(WaveBeam, SpeckleAloneHasNoFrequency) {
  // The same column without bands, 20 seeds, sampled at 5 ms and at 20 ms (the rule's interval at
  // E = 1e4, where the 0.05 s smoothing spans 3 samples): no frequency is confirmed, the reason is
  // given, and the passages resolve in at most 2 of 20. (Before the passages' noise came from the raw
  // beam's differences they resolved speckle in 20 of 20 at 20 ms. The autocorrelation alone still
  // resolves speckle at single heights, 15 of 20 at 5 ms: that is why the passages must agree.)
  for (double dt : {5e-3, 2e-2}) {
    int passages = 0;
    for (unsigned seed = 100; seed < 120; ++seed) {
      const int nt = static_cast<int>(std::lround(6.0 / dt));
      const BeamFrequency b = measure(flowing_field(200, nt, dt, 100, 0, 0, 1.0, seed), 200, dt, 100);
      const Measured f = combine_frequencies(b.passages_hz, b.autocorrelation_hz);
      EXPECT_FALSE(f.resolved) << dt << " s, seed " << seed << ": " << f.value << " (passages " << b.passages_hz.value
                               << ", autocorrelation " << b.autocorrelation_hz.value << ")";
      EXPECT_FALSE(f.reason.empty());
      passages += b.passages_hz.resolved;
    }
    EXPECT_LE(passages, 2) << dt;
  }
}

TEST(WaveBeam, FewSlowBandsAtCoarseSamplingArePassed) {
  // E = 1e4 on the paper scene: bands every 2.5 s rising at 50 m/s, four of them in a 10 s record
  // sampled every 20 ms, 1 m/s deep under speckle of 1 m/s, 20 seeds. The passages give 0.4 Hz within
  // 3 % in every seed. The autocorrelation confirms them in none (0 of 20, 24 Dec): one height holds too
  // few pairs at a 2.5 s lag to stand out, as on silo's E = 1e4 replicas (pooled over the heights it
  // confirmed 20 of 20, but blurred the period that drifts with height at E = 1e7: analysis/wave_beam.h).
  int agreed = 0;
  for (unsigned seed = 100; seed < 120; ++seed) {
    const BeamFrequency b = measure(flowing_field(250, 500, 0.02, 50, 2.5, 1.0, 1.0, seed), 250, 0.02, 50);
    ASSERT_TRUE(b.passages_hz.resolved) << seed << ": " << b.passages_hz.reason;
    EXPECT_NEAR(b.passages_hz.value * 2.5, 1.0, 0.03) << seed << ": " << b.passages_hz.value;
    const Measured f = combine_frequencies(b.passages_hz, b.autocorrelation_hz);
    if (!f.resolved) continue;
    ++agreed;
    EXPECT_NEAR(f.value * 2.5, 1.0, 0.05) << seed << ": " << f.value;
  }
  std::printf("the autocorrelation confirmed the passages in %d of 20 seeds\n", agreed);
}

TEST(WaveBeam, TooShortARecordSaysWhatItNeeds) {
  // Bands every 0.8 s in a record of 1.4 s (two bands at most at any height): no passage frequency
  // (3 bands needed), and the reason says so.
  const BeamFrequency b = measure(flowing_field(200, 280, 5e-3, 100, 0.8, 1.5, 0.3, 9), 200, 5e-3, 100);
  EXPECT_FALSE(b.passages_hz.resolved);
  EXPECT_NE(b.passages_hz.reason.find("3 bands"), std::string::npos) << b.passages_hz.reason;
}

TEST(WaveBeam, DecimatedHistoryKeepsTheFrequency) {
  // A history capped at a quarter of the field's values averages every four columns into one
  // (stride 4); the passages still give 1.25 Hz within 5 %.
  const int nb = 200, nt = 1200;
  const double dt = 5e-3, c = 100;
  BeamParams p;
  p.max_values = static_cast<std::size_t>(nb) * nt / 3;
  BeamHistory h(nb, p);
  for (const Column& col : flowing_field(nb, nt, dt, c, 0.8, 1.5, 1.0, 7)) h.add(col.vy, col.w);
  EXPECT_EQ(h.stride(), 4);
  EXPECT_LE(h.columns() * nb, p.max_values);
  const BeamFrequency b = h.measure(c * dt, dt);
  ASSERT_TRUE(b.passages_hz.resolved) << b.passages_hz.reason;
  EXPECT_NEAR(b.passages_hz.value * 0.8, 1.0, 0.05) << b.passages_hz.value;
  ASSERT_TRUE(b.autocorrelation_hz.resolved) << b.autocorrelation_hz.reason;
  EXPECT_NEAR(b.autocorrelation_hz.value * 0.8, 1.0, 0.05) << b.autocorrelation_hz.value;
}
