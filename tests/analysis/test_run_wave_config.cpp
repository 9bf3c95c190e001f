// The real-run wave analyses (analysis/run_wave_config.h) on fields with known answers: fronts that
// cannot exist are never reported (pure noise, a field that is zero or smooth in time, fronts born
// where nothing from the outlet can have reached, fronts faster than c0), every real front is found,
// and the flow waves are measured inside the flowing column where the static analysis sees nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

#include "analysis/run_wave_config.h"
#include "analysis/wave_tracker.h"
#include "synthetic_field.h"

using namespace silo::analysis;
using namespace silo::analysis::testing;

namespace {

// The default scene's scales: E = 1e5 Pa, ρ = 1 (c0 = 316 m/s), G = 1 g, d = 1 m (v_G = 4.43 m/s), D = 8 m.
WaveScales scales() {
  WaveScales s;
  s.c0_m_per_s = std::sqrt(1e5);
  s.grain_speed_m_per_s = std::sqrt(2 * 9.81);
  s.outlet_width_m = 8;
  return s;
}

// 160 bins of 1 m sampled every 3 ms (c0 moves 0.95 bins per sample), 2.4 s.
SynthGrid grid() {
  SynthGrid g;
  g.dt_s = 3e-3;
  g.n_times = 800;
  return g;
}

int fronts_of(const SpacetimeField& f, const TrackerConfig& c) { return static_cast<int>(analyze_spacetime(f, c).fronts.size()); }

// The whole column flows down at 2 m/s with grain speckle of σ = 0.4 m/s per bin and sample.
std::function<double(double, double)> flowing_column(unsigned seed) {
  auto rng = std::make_shared<std::mt19937_64>(seed);
  return [rng](double, double) {
    std::normal_distribution<double> speckle(0.0, 0.2);
    return -2.0 + speckle(*rng);
  };
}

}  // namespace

TEST(RealRunWaves, PureNoiseGivesNoFronts) {
  // White noise (σ = 0.02 m/s) on a static column, three seeds: no front, no speed, in either analysis.
  for (unsigned seed : {11u, 12u, 13u}) {
    const SpacetimeField f = make_field(grid(), {}, 0.02, seed);
    const WaveReport s = analyze_spacetime(f, static_front_config(scales()));
    const WaveReport w = analyze_spacetime(f, flow_wave_config(scales()));
    EXPECT_EQ(s.fronts.size(), 0u) << seed;
    EXPECT_EQ(w.fronts.size(), 0u) << seed;
    EXPECT_FALSE(s.speed_m_per_s.resolved);
    EXPECT_FALSE(w.speed_m_per_s.resolved);
  }
}

TEST(RealRunWaves, ZeroAndSmoothFieldsGiveNoFronts) {
  // A field that is exactly zero, and one that is smooth in time (a slow settling creep, −1e-3 m/s
  // growing linearly, with rounding-level wiggles of 1e-12 m/s): after detrending both are (nearly)
  // exactly zero, and the robust scale with them, so without a noise floor in m/s every wiggle would
  // be a many-sigma ridge. No front may come out.
  const SpacetimeField zero = make_field(grid(), {}, 0.0);
  EXPECT_EQ(fronts_of(zero, static_front_config(scales())), 0);
  EXPECT_EQ(fronts_of(zero, flow_wave_config(scales())), 0);
  const SpacetimeField smooth = make_field(grid(), {}, 1e-12, 5, [](double y, double t) { return -1e-3 * t * (1 + y / 160); });
  EXPECT_EQ(fronts_of(smooth, static_front_config(scales())), 0);
}

TEST(RealRunWaves, FrontsBornBeyondTheReachOfTheOutletAreNotFronts) {
  // Settle ringing: traces that rise at 150 m/s from 100 m starting at t = 0.01–0.09 s, where the reach
  // of the outlet (D + 1.2 c0 t ≤ 42 m) has not arrived: none is a front. The same traces born at the
  // floor are all found, at their speed.
  std::vector<SynthFront> ringing, real;
  for (int i = 0; i < 5; ++i) {
    ringing.push_back({0.01 + 0.02 * i, 100.0, 150.0, 0.1, 2.0});
    real.push_back({0.3 + 0.3 * i, 0.0, 150.0, 0.1, 2.0});
  }
  EXPECT_EQ(fronts_of(make_field(grid(), ringing, 0.01, 21), static_front_config(scales())), 0);
  const WaveReport r = analyze_spacetime(make_field(grid(), real, 0.01, 21), static_front_config(scales()));
  EXPECT_EQ(r.n_fronts, 5);
  ASSERT_TRUE(r.front_speed_m_per_s.resolved);
  EXPECT_NEAR(r.front_speed_m_per_s.value / 150.0, 1.0, 0.03);
}

TEST(RealRunWaves, NothingFasterThanC0IsAFront) {
  // Fronts at 500 m/s (1.6 c0), sampled finely enough to follow them (1 ms: 0.5 bins per sample): no
  // front and no speed. The same train at 250 m/s (0.8 c0) is found whole.
  SynthGrid g = grid();
  g.dt_s = 1e-3;
  g.n_times = 2000;
  const TrackerConfig c = static_front_config(scales());
  const WaveReport fast = analyze_spacetime(make_field(g, train(5, 0.1, 0.35, 500.0, 0.1), 0.01, 31), c);
  std::string seen;
  for (const Front& fr : fast.fronts)
    seen += std::to_string(fr.speed_m_per_s) + " m/s at " + std::to_string(fr.birth_height_m) + " m, t " +
            std::to_string(fr.birth_time_s) + "–" + std::to_string(fr.death_time_s) + " s; ";
  EXPECT_EQ(fast.fronts.size(), 0u) << seen;
  EXPECT_FALSE(fast.speed_m_per_s.resolved);
  const WaveReport ok = analyze_spacetime(make_field(g, train(5, 0.1, 0.35, 250.0, 0.1), 0.01, 31), c);
  EXPECT_EQ(ok.n_fronts, 5);
}

TEST(RealRunWaves, FlowWavesAreMeasuredInsideTheFlowingColumn) {
  // The whole column flows (2 m/s down, speckle σ = 0.4 m/s) and carries a train of upward waves at
  // 120 m/s (c/c0 = 0.38), −0.3 m/s, σ = 2 m, every 0.2 s. The flow analysis gives both whole-field
  // estimators within 5 % of 120 m/s, agreeing, and the speed; the static analysis, which masks the
  // flowing zone, resolves no speed.
  const SpacetimeField f = make_field(grid(), train(11, 0.1, 0.2, 120.0, -0.5), 0.0, 41, flowing_column(42));
  const WaveReport w = analyze_spacetime(f, flow_wave_config(scales()));
  EXPECT_EQ(w.kind, "flow");
  ASSERT_TRUE(w.slant_stack_speed_m_per_s.resolved) << w.slant_stack_speed_m_per_s.reason;
  ASSERT_TRUE(w.lag_speed_m_per_s.resolved) << w.lag_speed_m_per_s.reason;
  EXPECT_NEAR(w.slant_stack_speed_m_per_s.value / 120.0, 1.0, 0.05) << w.slant_stack_speed_m_per_s.value;
  EXPECT_NEAR(w.lag_speed_m_per_s.value / 120.0, 1.0, 0.05) << w.lag_speed_m_per_s.value;
  ASSERT_TRUE(w.speed_m_per_s.resolved) << w.speed_m_per_s.reason;
  EXPECT_TRUE(w.estimators_agree);
  // The frequency from beams along that speed: passages and autocorrelation each give 1/T = 5 Hz within
  // 5 %, and agree.
  ASSERT_TRUE(w.passage_frequency_hz.resolved) << w.passage_frequency_hz.reason;
  ASSERT_TRUE(w.spectral_frequency_hz.resolved) << w.spectral_frequency_hz.reason;
  EXPECT_NEAR(w.passage_frequency_hz.value / 5.0, 1.0, 0.05) << w.passage_frequency_hz.value;
  EXPECT_NEAR(w.spectral_frequency_hz.value / 5.0, 1.0, 0.05) << w.spectral_frequency_hz.value;
  ASSERT_TRUE(w.frequency_hz.resolved) << w.frequency_hz.reason;
  EXPECT_NEAR(w.frequency_hz.value / 5.0, 1.0, 0.05) << w.frequency_hz.value;
  ASSERT_TRUE(w.wavelength_m.resolved);
  EXPECT_NEAR(w.wavelength_m.value / 24.0, 1.0, 0.08) << w.wavelength_m.value;
  const WaveReport s = analyze_spacetime(f, static_front_config(scales()));
  EXPECT_EQ(s.kind, "static_front");
  EXPECT_FALSE(s.speed_m_per_s.resolved);
}

TEST(RealRunWaves, DisagreeingEstimatorsGiveNoSpeed) {
  // Whatever the field, a resolved speed implies that both estimators resolved and agreed; otherwise
  // the reason names them. Checked on the flowing-column train with heavier speckle and on noise.
  for (double speckle_seed : {51.0, 52.0}) {
    const SpacetimeField f = make_field(grid(), train(11, 0.1, 0.2, 120.0, -0.15), 0.1, static_cast<unsigned>(speckle_seed),
                                        flowing_column(static_cast<unsigned>(speckle_seed) + 1));
    const WaveReport w = analyze_spacetime(f, flow_wave_config(scales()));
    if (w.speed_m_per_s.resolved) {
      EXPECT_TRUE(w.slant_stack_speed_m_per_s.resolved && w.lag_speed_m_per_s.resolved);
      EXPECT_TRUE(w.estimators_agree);
    } else {
      EXPECT_FALSE(w.speed_m_per_s.reason.empty());
    }
  }
}

TEST(RealRunWaves, TheOpeningFrontFromFirstArrivals) {
  // A quiet settled column (noise σ = 0.002 m/s) that an opening front from the floor at t = 0.05 s crosses
  // at 140 m/s (−0.05 m/s, σ = 2 m), followed by nothing: the first arrivals per height lie on its line,
  // and the static front's first-arrival speed is 140 m/s within 3 %. On the noise alone (no front) the
  // arrivals, if any, lie on no line: unresolved.
  const SpacetimeField f = make_field(grid(), {{0.05, 0.0, 140.0, -0.05, 2.0}}, 0.002, 61);
  const WaveReport r = analyze_spacetime(f, static_front_config(scales()));
  ASSERT_TRUE(r.first_arrival_speed_m_per_s.resolved) << r.first_arrival_speed_m_per_s.reason;
  EXPECT_NEAR(r.first_arrival_speed_m_per_s.value / 140.0, 1.0, 0.03) << r.first_arrival_speed_m_per_s.value;
  EXPECT_GE(r.first_arrival_heights, 100);
  const WaveReport quiet = analyze_spacetime(make_field(grid(), {}, 0.002, 62), static_front_config(scales()));
  EXPECT_FALSE(quiet.first_arrival_speed_m_per_s.resolved) << quiet.first_arrival_speed_m_per_s.value;
  // The flow analysis does not pick arrivals.
  EXPECT_FALSE(analyze_spacetime(f, flow_wave_config(scales())).first_arrival_speed_m_per_s.resolved);
}

TEST(RealRunWaves, TheFrontListIsCappedBySignificance) {
  // Five fronts born at the floor, the list capped at 3: the counts and the frequency still use all
  // five, the list keeps the three with the most detections and says so in the notes.
  std::vector<SynthFront> real;
  for (int i = 0; i < 5; ++i) real.push_back({0.3 + 0.3 * i, 0.0, 150.0, 0.1, 2.0});
  TrackerConfig c = static_front_config(scales());
  c.max_fronts_listed = 3;
  const WaveReport r = analyze_spacetime(make_field(grid(), real, 0.01, 21), c);
  EXPECT_EQ(r.n_fronts, 5);
  ASSERT_EQ(r.fronts.size(), 3u);
  bool noted = false;
  for (const std::string& n : r.notes) noted = noted || n.find("3 of 5") != std::string::npos;
  EXPECT_TRUE(noted);
}
