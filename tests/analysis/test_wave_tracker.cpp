// WaveTracker / analyze_spacetime on synthetic fields with known answers (tests/analysis/synthetic_field.h).
//
// Unless a test says otherwise: 160 bins of 1 m, fronts are Gaussian bumps of σ = 2 m and amplitude
// −0.1 m/s born at the bottom, white noise σ = 0.02 m/s (a peak signal-to-noise ratio of 5 per bin).
// A front at c moving u = c·dt/bin bins per sample; every case keeps 0.05 ≤ u ≤ 6, the range the
// tracker is configured to follow.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/json.h"
#include "analysis/wave_tracker.h"
#include "synthetic_field.h"

using namespace silo::analysis;
using namespace silo::analysis::testing;

namespace {

constexpr double kSpeedTol = 0.03;  // the 3 %
constexpr double kFreqTol = 0.05;   // and 5 %

void expect_rel_near(double value, double truth, double tol, const char* what) {
  EXPECT_NEAR(value / truth, 1.0, tol) << what << " = " << value << ", truth " << truth;
}

// A grid long enough for n fronts every period plus one crossing of the 160 m column.
SynthGrid grid_for(double speed, double dt, int n_fronts, double period) {
  SynthGrid g;
  g.dt_s = dt;
  const double crossing = g.n_bins * g.bin_m / speed;
  g.n_times = static_cast<int>((20 * dt + (n_fronts - 1) * period + crossing) / dt) + 40;
  return g;
}

}  // namespace

// ---- single fronts, 50 to 3000 m/s, at several sample intervals ---------------------------------

struct SingleCase {
  double speed_m_per_s, dt_s;
};
// Readable test names: "c300_dt0.003".
void PrintTo(const SingleCase& c, std::ostream* os) { *os << "c" << c.speed_m_per_s << "_dt" << c.dt_s; }

class SingleFront : public ::testing::TestWithParam<SingleCase> {};

TEST_P(SingleFront, SpeedWithinThreePercentFromEveryEstimator) {
  // One front: the tracker must confirm exactly one, and the front fit, the slant stack, the lag
  // correlation and their combination must each give c within 3 %. A single front has no frequency.
  const auto [c, dt] = GetParam();
  const SynthGrid g = grid_for(c, dt, 1, 0.0);
  const SpacetimeField f = make_field(g, {{20 * dt, 0.0, c, -0.1, 2.0}}, 0.02, 11);
  const WaveReport r = analyze_spacetime(f);
  ASSERT_EQ(r.n_fronts, 1);
  ASSERT_TRUE(r.speed_m_per_s.resolved) << r.speed_m_per_s.reason;
  expect_rel_near(r.fronts[0].speed_m_per_s, c, kSpeedTol, "front fit");
  ASSERT_TRUE(r.slant_stack_speed_m_per_s.resolved) << r.slant_stack_speed_m_per_s.reason;
  ASSERT_TRUE(r.lag_speed_m_per_s.resolved) << r.lag_speed_m_per_s.reason;
  expect_rel_near(r.slant_stack_speed_m_per_s.value, c, kSpeedTol, "slant stack");
  expect_rel_near(r.lag_speed_m_per_s.value, c, kSpeedTol, "lag correlation");
  expect_rel_near(r.speed_m_per_s.value, c, kSpeedTol, "combined");
  EXPECT_GT(r.speed_m_per_s.error, 0.0);
  EXPECT_FALSE(r.frequency_hz.resolved);
  EXPECT_FALSE(r.frequency_hz.reason.empty());
  EXPECT_EQ(r.dominant_polarity, -1);
}

// u = c dt / 1 m: 50 m/s at 0.02 s → 1; 300 at 3e-3 → 0.9; 1000 at 1e-3 → 1; 3000 at 6e-4 → 1.8 (the
// recommended interval for c0 = 3162 m/s); 3000 at 3e-4 → 0.9; 100 at 1e-3 → 0.1 (finely sampled).
INSTANTIATE_TEST_SUITE_P(SpeedsAndIntervals, SingleFront,
                         ::testing::Values(SingleCase{50, 0.02}, SingleCase{300, 3e-3}, SingleCase{1000, 1e-3},
                                           SingleCase{3000, 6e-4}, SingleCase{3000, 3e-4}, SingleCase{100, 1e-3}));

// ---- trains ------------------------------------------------------------------------------------

struct TrainCase {
  double speed_m_per_s, dt_s, period_s;
  int n_fronts;
};
// Readable test names.
void PrintTo(const TrainCase& c, std::ostream* os) {
  *os << "c" << c.speed_m_per_s << "_dt" << c.dt_s << "_T" << c.period_s << "_n" << c.n_fronts;
}

class Train : public ::testing::TestWithParam<TrainCase> {};

TEST_P(Train, CountsFrontsExactlyAndRecoversSpeedFrequencyWavelength) {
  // A clean train of n fronts every T: exactly n fronts, c within 3 %, f = 1/T within 5 %, and the
  // wavelength λ = c T (both c/f and the measured spacing) within 5 %.
  const auto [c, dt, period, n] = GetParam();
  const SynthGrid g = grid_for(c, dt, n, period);
  const SpacetimeField f = make_field(g, train(n, 20 * dt, period, c, -0.1), 0.02, 5);
  const WaveReport r = analyze_spacetime(f);
  EXPECT_EQ(r.n_fronts, n);
  ASSERT_TRUE(r.speed_m_per_s.resolved) << r.speed_m_per_s.reason;
  expect_rel_near(r.speed_m_per_s.value, c, kSpeedTol, "speed");
  expect_rel_near(r.slant_stack_speed_m_per_s.value, c, kSpeedTol, "slant stack");
  expect_rel_near(r.lag_speed_m_per_s.value, c, kSpeedTol, "lag correlation");
  EXPECT_TRUE(r.estimators_agree);
  ASSERT_TRUE(r.frequency_hz.resolved) << r.frequency_hz.reason;
  expect_rel_near(r.frequency_hz.value, 1.0 / period, kFreqTol, "frequency");
  expect_rel_near(r.passage_frequency_hz.value, 1.0 / period, kFreqTol, "passage frequency");
  ASSERT_TRUE(r.wavelength_m.resolved) << r.wavelength_m.reason;
  expect_rel_near(r.wavelength_m.value, c * period, kFreqTol, "wavelength c/f");
  ASSERT_TRUE(r.spacing_wavelength_m.resolved) << r.spacing_wavelength_m.reason;
  expect_rel_near(r.spacing_wavelength_m.value, c * period, kFreqTol, "wavelength from spacing");
}

// λ = c T: 300 m/s × 0.16 s = 48 m; 3000 × 0.016 = 48 m at the coarse-but-recommended 6e-4 s;
// 50 × 0.96 = 48 m; 1000 × 0.07 = 70 m.
INSTANTIATE_TEST_SUITE_P(SpeedsAndIntervals, Train,
                         ::testing::Values(TrainCase{300, 3e-3, 0.16, 8}, TrainCase{3000, 6e-4, 0.016, 8},
                                           TrainCase{50, 0.02, 0.96, 6}, TrainCase{1000, 1e-3, 0.07, 6}));

TEST(WaveTracker, SpectralPeakGivesTheTrainFrequency) {
  // 300 m/s every 0.05 s for 3.3 s (66 fronts, 1100 samples of 3 ms: one Welch segment of 1024 holds
  // 1024 × 3e-3 / 0.05 = 61 periods, so the peak sits at bin ≈ 61): f = 20 Hz within 5 %.
  const double c = 300, dt = 3e-3, period = 0.05;
  SynthGrid g;
  g.dt_s = dt;
  g.n_times = 1100;
  const SpacetimeField f = make_field(g, train(66, 20 * dt, period, c, -0.1), 0.02, 8);
  const WaveReport r = analyze_spacetime(f);
  ASSERT_TRUE(r.spectral_frequency_hz.resolved) << r.spectral_frequency_hz.reason;
  expect_rel_near(r.spectral_frequency_hz.value, 20.0, kFreqTol, "spectral frequency");
  expect_rel_near(r.frequency_hz.value, 20.0, kFreqTol, "frequency");
}

TEST(WaveTracker, DownwardMeanFlowDoesNotMatter) {
  // The grains fall at 2–3 m/s (varying with height) while the fronts rise at 300 m/s: the anomaly
  // removes the mean per bin, so the answers are those of the flow-free train.
  const double c = 300, dt = 3e-3, period = 0.16;
  const int n = 8;
  const SynthGrid g = grid_for(c, dt, n, period);
  const auto flow = [](double y, double) { return -2.0 * (1.0 + 0.5 * std::sin(y / 20.0)); };
  const WaveReport r = analyze_spacetime(make_field(g, train(n, 20 * dt, period, c, -0.1), 0.02, 9, flow));
  EXPECT_EQ(r.n_fronts, n);
  expect_rel_near(r.speed_m_per_s.value, c, kSpeedTol, "speed");
  expect_rel_near(r.frequency_hz.value, 1.0 / period, kFreqTol, "frequency");
}

TEST(WaveTracker, AttenuatedFrontsDieOutWhereTheyFadeIntoNoise) {
  // Amplitude 0.1 e^{−h/40} against noise 0.02: the bump falls below the noise (SNR 1) at
  // h = 40 ln 5 ≈ 64 m, so every front must die out between 20 m and 100 m, still rising at c.
  const double c = 300, dt = 3e-3, period = 0.16;
  const int n = 5;
  const SynthGrid g = grid_for(c, dt, n, period);
  const WaveReport r = analyze_spacetime(make_field(g, train(n, 20 * dt, period, c, -0.1, 2.0, 40.0), 0.02, 4));
  ASSERT_GE(r.n_fronts, n);
  for (const Front& fr : r.fronts) {
    EXPECT_LT(fr.death_height_m, 100.0);
    EXPECT_GT(fr.death_height_m, 20.0);
  }
  expect_rel_near(r.speed_m_per_s.value, c, kSpeedTol, "speed");
  // The amplitude fades: the birth amplitude exceeds the death amplitude for every front.
  for (const Front& fr : r.fronts) EXPECT_GT(fr.birth_amplitude_m_per_s, fr.death_amplitude_m_per_s);
}

TEST(WaveTracker, PositiveFrontsArePositivePolarity) {
  // The same train with +0.1 m/s bumps: the fronts are positive and still counted exactly.
  const double c = 1000, dt = 1e-3, period = 0.05;
  const int n = 6;
  const SynthGrid g = grid_for(c, dt, n, period);
  const WaveReport r = analyze_spacetime(make_field(g, train(n, 20 * dt, period, c, +0.1), 0.02, 2));
  EXPECT_EQ(r.dominant_polarity, +1);
  EXPECT_EQ(r.n_fronts_positive, n);
  EXPECT_EQ(r.n_fronts, n);
}

// ---- never invent a number --------------------------------------------------------------------------

TEST(WaveTracker, PureNoiseHasNoFronts) {
  // White noise (and noise on top of a downward flow), three seeds: no front, every speed unresolved.
  SynthGrid g;
  g.n_times = 1500;
  for (unsigned seed : {1u, 2u, 3u}) {
    for (bool with_flow : {false, true}) {
      const auto flow = [&](double y, double) { return with_flow ? -2.0 - 0.01 * y : 0.0; };
      const WaveReport r = analyze_spacetime(make_field(g, {}, 0.05, seed, flow));
      EXPECT_EQ(r.n_fronts, 0) << "seed " << seed;
      EXPECT_TRUE(r.fronts.empty());
      EXPECT_FALSE(r.speed_m_per_s.resolved);
      EXPECT_FALSE(r.slant_stack_speed_m_per_s.resolved);
      EXPECT_FALSE(r.lag_speed_m_per_s.resolved);
      EXPECT_FALSE(r.frequency_hz.resolved);
      EXPECT_TRUE(std::isnan(r.speed_m_per_s.value));
      EXPECT_FALSE(r.speed_m_per_s.reason.empty());
    }
  }
}

TEST(WaveTracker, FrontsCrossingTheColumnBetweenSamplesAreUnresolved) {
  // 3000 m/s sampled every 0.05 s: a front crosses the 160 m column in 0.053 s, so it shows in at most
  // one or two columns (150 bins apart). Nothing can be tracked: no front, speed unresolved, and the
  // reason names the coarse sampling (the strong ridges that never linked).
  SynthGrid g;
  g.dt_s = 0.05;
  g.n_times = 400;
  const SpacetimeField f = make_field(g, train(30, 1.0, 0.61, 3000.0, -0.1), 0.01, 6);
  const WaveReport r = analyze_spacetime(f);
  EXPECT_EQ(r.n_fronts, 0);
  EXPECT_FALSE(r.speed_m_per_s.resolved);
  EXPECT_NE(r.speed_m_per_s.reason.find("sampling too coarse"), std::string::npos) << r.speed_m_per_s.reason;
  EXPECT_GT(r.n_orphan_strong_detections, 10);
}

TEST(WaveTracker, TooFewFrontsForAFrequency) {
  // Two fronts give a speed but not a passage frequency (3 passages needed).
  const double c = 300, dt = 3e-3, period = 0.2;
  const SynthGrid g = grid_for(c, dt, 2, period);
  const WaveReport r = analyze_spacetime(make_field(g, train(2, 20 * dt, period, c, -0.1), 0.02, 3));
  EXPECT_EQ(r.n_fronts, 2);
  EXPECT_TRUE(r.speed_m_per_s.resolved);
  EXPECT_FALSE(r.passage_frequency_hz.resolved);
  EXPECT_NE(r.passage_frequency_hz.reason.find("needed"), std::string::npos);
}

// ---- incremental = batch; live fronts ----------------------------------------------------------------

TEST(WaveTracker, IncrementalEqualsBatchAndLiveFrontsFollowTheTruth) {
  // Feeding the columns one by one gives exactly the batch answer; halfway, every live front's current
  // height is within 2 bins of a true front's height y = c (t − t_birth).
  const double c = 300, dt = 3e-3, period = 0.16;
  const int n = 6;
  const SynthGrid g = grid_for(c, dt, n, period);
  const auto fronts = train(n, 20 * dt, period, c, -0.1);
  const SpacetimeField f = make_field(g, fronts, 0.02, 5);
  WaveTracker tracker(f.height_m);
  const std::size_t half = f.n_times() / 2;
  for (std::size_t k = 0; k < f.n_times(); ++k) {
    tracker.add_column(f.column(k));
    if (k != half) continue;
    const auto live = tracker.live_fronts();
    ASSERT_FALSE(live.empty());
    for (const LiveFront& lf : live) {
      double best = 1e9;
      for (const SynthFront& s : fronts) best = std::min(best, std::abs(lf.current_height_m - c * (f.time_s[k] - s.birth_time_s)));
      EXPECT_LT(best, 2.0) << "live front " << lf.id << " at " << lf.current_height_m;
      EXPECT_NEAR(lf.speed_m_per_s / c, 1.0, 0.1);
    }
  }
  const WaveReport inc = tracker.report();
  const WaveReport batch = analyze_spacetime(f);
  EXPECT_EQ(inc.n_fronts, batch.n_fronts);
  EXPECT_EQ(inc.speed_m_per_s.value, batch.speed_m_per_s.value);
  EXPECT_EQ(inc.frequency_hz.value, batch.frequency_hz.value);
  EXPECT_EQ(to_json(inc).dump(), to_json(batch).dump());
}

TEST(WaveTracker, JsonHasUnitsInKeysAndNullForUnresolved) {
  // Pure noise: speed is unresolved → "speed_m_per_s": null with a reason; keys carry units.
  SynthGrid g;
  g.n_times = 300;
  const nlohmann::json j = to_json(analyze_spacetime(make_field(g, {}, 0.05, 1)));
  ASSERT_TRUE(j.contains("speed_m_per_s"));
  EXPECT_TRUE(j["speed_m_per_s"].is_null());
  EXPECT_FALSE(j["speed_resolved"].get<bool>());
  EXPECT_TRUE(j.contains("speed_unresolved_reason"));
  EXPECT_TRUE(j.contains("frequency_hz"));
  EXPECT_TRUE(j.contains("wavelength_m"));
  EXPECT_EQ(j["n_fronts"].get<int>(), 0);
}

TEST(WaveTracker, MinimumFrontSpeedRejectsTheRisingFlowingZone) {
  // The flowing zone's edge rises at 20 m/s from t = 0.1 s (vy drops by 2 m/s below it, smoothed over
  // 5 m) while 8 fronts rise at 300 m/s. The edge is an upward-moving feature too; with
  // min_front_speed_m_per_s = 60 it is not a front: exactly 8 fronts, their own fits give c within 3 %
  // and the frequency 1/T within 5 %. (The global estimators still see the edge's plateau; see
  // docs/analysis.md, "Limits".)
  const double c = 300, dt = 3e-3, period = 0.16;
  SynthGrid g;
  g.dt_s = dt;
  g.n_times = 800;
  const auto zone = [](double y, double t) {
    const double edge = t > 0.1 ? 20.0 * (t - 0.1) : 0.0;
    return t > 0.1 ? -2.0 / (1.0 + std::exp((y - edge) / 5.0)) : 0.0;
  };
  TrackerConfig cfg;
  cfg.min_front_speed_m_per_s = 60;
  const WaveReport r = analyze_spacetime(make_field(g, train(8, 0.3, period, c, -0.1), 0.02, 1, zone), cfg);
  EXPECT_EQ(r.n_fronts, 8);
  ASSERT_TRUE(r.front_speed_m_per_s.resolved);
  expect_rel_near(r.front_speed_m_per_s.value, c, kSpeedTol, "front fits");
  expect_rel_near(r.frequency_hz.value, 1.0 / period, kFreqTol, "frequency");
  for (const Front& f : r.fronts) EXPECT_GT(f.speed_m_per_s, 60.0);
}

TEST(WaveTracker, UnusableFieldIsReportedNotThrown) {
  // Four bins (fewer than the tracker's 8) and an empty field: every number unresolved with a reason.
  SynthGrid g;
  g.n_bins = 4;
  g.n_times = 50;
  const WaveReport r = analyze_spacetime(make_field(g, {}, 0.05, 1));
  EXPECT_FALSE(r.speed_m_per_s.resolved);
  EXPECT_FALSE(r.notes.empty());
  const WaveReport e = analyze_spacetime(SpacetimeField{});
  EXPECT_FALSE(e.frequency_hz.resolved);
  EXPECT_EQ(e.n_fronts, 0);
}
