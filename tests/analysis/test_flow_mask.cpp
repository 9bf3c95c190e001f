// The real-run field of the global estimators (global_field.h): centred median baseline, flowing-zone
// mask, block-mean removal, and the tracker on a synthetic silo with a strong flowing zone.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

#include "analysis/baseline.h"
#include "analysis/flow_mask.h"
#include "analysis/wave_tracker.h"
#include "synthetic_field.h"

using namespace silo::analysis;
using namespace silo::analysis::testing;

namespace {

// The static-packing settings real runs used before analysis/run_wave_config.h (v_flow = 0.05 v_G = 0.22 m/s at G = 1 g, d = 1 m).
TrackerConfig real_run_config() {
  TrackerConfig t;
  t.min_front_speed_m_per_s = 31.6;
  t.detrend_half_window_samples = 16;
  t.flow_mask_speed_m_per_s = 0.22;
  t.flow_mask_margin_bins = 4;
  t.flow_mask_hold_samples = 32;
  t.remove_block_mean = true;
  t.track_global_field = true;
  return t;
}

// A silo: below the flowing zone's top h(t) = 10 m + 25 m/s · t the grains fall at 2 m/s with speckle
// of σ = 0.5 m/s per bin and sample; above it the packing decelerates into a slow ramp
// −0.3 exp(−(y − h)/8) m/s (the edge's precursor, which a causal running mean lags), and every 0.3 s
// the whole static column rings at once (+0.05 m/s for 30 ms: an infinite apparent speed).
std::function<double(double, double)> silo_flow(unsigned seed) {
  auto rng = std::make_shared<std::mt19937_64>(seed);
  return [rng](double y, double t) {
    std::normal_distribution<double> speckle(0.0, 0.5);
    const double top = 10.0 + 25.0 * t;
    if (y < top) return -2.0 + speckle(*rng);
    const double ring = std::fmod(t, 0.3) < 0.03 ? 0.05 : 0.0;
    return -0.3 * std::exp(-(y - top) / 8.0) + ring;
  };
}

}  // namespace

TEST(CentredBaseline, FollowsARampExactlyAndIgnoresAShortPulse) {
  // Bin 0: vy = 0.01 k (a ramp); bin 1: vy = 0.3 plus a 5-sample pulse of −1 at k = 40…44; bin 2 empty.
  // With D = 8 the median of the 17 values around k is the ramp's centre value (b = 0.01 k, r = 0) and,
  // in bin 1, 0.3 whenever the pulse fills fewer than 9 of them (r = −1 on the pulse, 0 elsewhere);
  // the output is D columns late, and the empty bin stays NaN.
  CentredBaseline b(3, 8);
  std::vector<double> d, base, r;
  int out = 0;
  for (int k = 0; k < 80; ++k) {
    const double pulse = (k >= 40 && k < 45) ? -1.0 : 0.0;
    const bool ready = b.push({0.01 * k, 0.3 + pulse, std::nan("")}, d, base, r);
    EXPECT_EQ(ready, k >= 16) << k;
    if (!ready) continue;
    const int centre = k - 8;
    EXPECT_NEAR(d[0], 0.01 * centre, 1e-12);
    EXPECT_NEAR(base[0], 0.01 * centre, 1e-12) << centre;
    EXPECT_NEAR(r[0], 0.0, 1e-12) << centre;
    EXPECT_NEAR(base[1], 0.3, 1e-12) << centre;
    EXPECT_NEAR(r[1], (centre >= 40 && centre < 45) ? -1.0 : 0.0, 1e-12) << centre;
    EXPECT_TRUE(std::isnan(r[2]));
    ++out;
  }
  EXPECT_EQ(out, 80 - 16);
}

TEST(FlowMask, MasksFlowingBinsWithMarginAndHoldAndEmptyBins) {
  // 20 bins, v_flow = 0.5, margin 2, hold 3: bins 0–4 flow (b = −1) for 5 columns, then stop; bin 19
  // is empty. While flowing, bins 0–6 are masked (margin 2); they stay masked 3 more columns, then
  // open. The empty bin is masked throughout; with v_flow = 0 only it is.
  FlowMask m(20, 0.5, 2, 3);
  FlowMask off(20, 0.0, 2, 3);
  std::vector<double> w, w_off;
  for (int k = 0; k < 12; ++k) {
    std::vector<double> b(20, -0.1);
    b[19] = std::nan("");
    if (k < 5)
      for (int j = 0; j < 5; ++j) b[j] = -1.0;
    m.update(b, w);
    off.update(b, w_off);
    const bool masked = k < 5 + 3;
    for (int j = 0; j < 19; ++j) {
      EXPECT_EQ(w[j], (masked && j <= 6) ? 0.0 : 1.0) << "k " << k << " j " << j;
      EXPECT_EQ(w_off[j], 1.0);
    }
    EXPECT_EQ(w[19], 0.0);
    EXPECT_EQ(w_off[19], 0.0);
  }
}

// The synthetic silo of the two tests below: 8 fronts at c every T from t = 0.3 s over silo_flow,
// sampled every 3 ms for 2.4 s.
namespace {
constexpr double kSiloFrontSpeed = 300, kSiloFrontPeriod = 0.25;
SpacetimeField silo_with_fronts() {
  SynthGrid g;
  g.dt_s = 3e-3;
  g.n_times = 800;
  return make_field(g, train(8, 0.3, kSiloFrontPeriod, kSiloFrontSpeed, -0.1), 0.02, 3, silo_flow(7));
}
}  // namespace

TEST(FlowMask, FrontsAboveAStrongFlowingZoneKeepTheirSpeed) {
  // 8 fronts (−0.1 m/s, σ = 2 m) rise at 300 m/s every 0.25 s from t = 0.3 s through a silo whose
  // flowing zone (2 m/s down, speckle 0.5 m/s, top rising at 25 m/s from 10 m, a decelerating ramp
  // above it, the whole column ringing every 0.3 s; silo_flow) grows from the bottom; sampled every
  // 3 ms (0.9 bins/sample), 160 bins, 2.4 s. With the real-run settings the slant stack, the lag
  // correlation and the fronts' own fits each give c within 3 %, the two estimators agree within
  // their errors, every front is upward, all 8 are found, and f = 1/T = 4 Hz and λ = c T = 75 m (c/f
  // and the spacing) come out within 5 %.
  const double c = kSiloFrontSpeed, period = kSiloFrontPeriod;
  const SpacetimeField f = silo_with_fronts();
  const WaveReport r = analyze_spacetime(f, real_run_config());
  EXPECT_EQ(r.n_fronts, 8);
  ASSERT_TRUE(r.slant_stack_speed_m_per_s.resolved) << r.slant_stack_speed_m_per_s.reason;
  ASSERT_TRUE(r.lag_speed_m_per_s.resolved) << r.lag_speed_m_per_s.reason;
  EXPECT_NEAR(r.slant_stack_speed_m_per_s.value / c, 1.0, 0.03) << r.slant_stack_speed_m_per_s.value;
  EXPECT_NEAR(r.lag_speed_m_per_s.value / c, 1.0, 0.03) << r.lag_speed_m_per_s.value;
  EXPECT_TRUE(r.estimators_agree);
  ASSERT_TRUE(r.front_speed_m_per_s.resolved);
  EXPECT_NEAR(r.front_speed_m_per_s.value / c, 1.0, 0.03) << r.front_speed_m_per_s.value;
  for (const Front& fr : r.fronts) EXPECT_GT(fr.speed_m_per_s, 0.0);
  ASSERT_TRUE(r.frequency_hz.resolved) << r.frequency_hz.reason;
  EXPECT_NEAR(r.frequency_hz.value * period, 1.0, 0.05) << r.frequency_hz.value;
  ASSERT_TRUE(r.wavelength_m.resolved && r.spacing_wavelength_m.resolved);
  EXPECT_NEAR(r.wavelength_m.value / (c * period), 1.0, 0.05) << r.wavelength_m.value;
  EXPECT_NEAR(r.spacing_wavelength_m.value / (c * period), 1.0, 0.05) << r.spacing_wavelength_m.value;
}

TEST(FlowMask, WithoutTheMaskTheFlowingZoneSpoilsTheGlobalSpeed) {
  // The same silo with the default settings (the tracker's own anomaly, no mask): the flowing zone's
  // speckle and ramp dominate the global estimators, so at least one of them is unresolved or more
  // than 10 % off. This is what the mask is for (and shows the case above is not trivially passed).
  const double c = kSiloFrontSpeed;
  const SpacetimeField f = silo_with_fronts();
  TrackerConfig plain;
  plain.min_front_speed_m_per_s = 31.6;
  const WaveReport r = analyze_spacetime(f, plain);
  const auto good = [&](const Measured& m) { return m.resolved && std::abs(m.value / c - 1.0) < 0.10; };
  EXPECT_FALSE(good(r.slant_stack_speed_m_per_s) && good(r.lag_speed_m_per_s))
      << r.slant_stack_speed_m_per_s.value << " " << r.lag_speed_m_per_s.value;
}

TEST(FlowMask, RealRunSettingsFindNoFrontsInNoise) {
  // Pure noise (σ = 0.02 m/s) above the same flowing zone, no fronts: no confirmed front at all, so
  // every speed is unresolved (the zone's edge and ringing are not fronts).
  SynthGrid g;
  g.dt_s = 3e-3;
  g.n_times = 800;
  const WaveReport r = analyze_spacetime(make_field(g, {}, 0.02, 4, silo_flow(8)), real_run_config());
  EXPECT_EQ(r.n_fronts, 0);
  EXPECT_FALSE(r.speed_m_per_s.resolved);
}
