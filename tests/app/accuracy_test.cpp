// Unit tests of `silo accuracy`'s pieces: the relative errors and the spacetime L2 difference with
// hand-computed answers, nearest-time resampling, the verdict, the rung table and the plot's geometry.
#include <gtest/gtest.h>

#include <cmath>

#include "app/accuracy/accuracy_metrics.h"
#include "app/accuracy/accuracy_report.h"
#include "app/accuracy/accuracy_rungs.h"
#include "render/scatter_plot.h"

namespace {

using namespace silo;
using namespace silo::app;
using analysis::Measured;
using analysis::SpacetimeField;

SpacetimeField field(std::vector<double> t, std::vector<double> h, std::vector<double> vy) {
  SpacetimeField f;
  f.time_s = std::move(t);
  f.height_m = std::move(h);
  f.vy_m_per_s = std::move(vy);
  return f;
}

TEST(AccuracyMetrics, RelativeErrorOfTwoValues) {
  // |110 − 100| / |100| = 0.1; the sign of the reference does not matter: |−90 − (−100)| / 100 = 0.1.
  const RelativeError e = relative_error(Measured::of(110, 1), Measured::of(100, 1));
  ASSERT_TRUE(e.resolved);
  EXPECT_DOUBLE_EQ(e.value, 0.1);
  EXPECT_NEAR(relative_error(Measured::of(-90, 1), Measured::of(-100, 1)).value, 0.1, 1e-15);
  EXPECT_DOUBLE_EQ(relative_error(Measured::of(7, 1), Measured::of(7, 1)).value, 0.0);
}

TEST(AccuracyMetrics, UnresolvedSaysWhichSideAndWhy) {
  RelativeError e = relative_error(Measured::unresolved("too few fronts"), Measured::of(1, 0));
  EXPECT_FALSE(e.resolved);
  EXPECT_TRUE(std::isnan(e.value));
  EXPECT_EQ(e.reason, "unresolved in the rung: too few fronts");
  e = relative_error(Measured::of(1, 0), Measured::unresolved("no exits"));
  EXPECT_EQ(e.reason, "unresolved in the reference: no exits");
  EXPECT_FALSE(relative_error(Measured::of(1, 0), Measured::of(0, 0)).resolved);
}

TEST(AccuracyMetrics, NearestTimeIndex) {
  const std::vector<double> t = {0.0, 0.5, 1.0};
  EXPECT_EQ(nearest_time_index(t, -1.0), 0u);
  EXPECT_EQ(nearest_time_index(t, 0.2), 0u);
  EXPECT_EQ(nearest_time_index(t, 0.25), 0u);  // a tie goes to the earlier sample
  EXPECT_EQ(nearest_time_index(t, 0.3), 1u);
  EXPECT_EQ(nearest_time_index(t, 0.5), 1u);
  EXPECT_EQ(nearest_time_index(t, 0.9), 2u);
  EXPECT_EQ(nearest_time_index(t, 5.0), 2u);
}

TEST(AccuracyMetrics, RelativeL2OfKnownFields) {
  // ref = [[3, 0], [0, 4]]: ||ref||² = 25. rung = [[0, 0], [0, 4]]: ||rung − ref||² = 9. e = sqrt(9/25) = 0.6.
  const auto ref = field({0, 1}, {0.5, 1.5}, {3, 0, 0, 4});
  const auto rung = field({0, 1}, {0.5, 1.5}, {0, 0, 0, 4});
  const RelativeError e = relative_l2(rung, ref);
  ASSERT_TRUE(e.resolved) << e.reason;
  EXPECT_DOUBLE_EQ(e.value, 0.6);
  EXPECT_DOUBLE_EQ(relative_l2(ref, ref).value, 0.0);
}

TEST(AccuracyMetrics, RelativeL2SkipsBinsWithoutData) {
  // The rung's bin (t = 1, h = 1.5) is empty: only the other three cells count.
  // diff² = (0 − 3)² = 9, ref² = 3² + 0² + 0² = 9 → e = 1.
  const auto ref = field({0, 1}, {0.5, 1.5}, {3, 0, 0, 4});
  const auto rung = field({0, 1}, {0.5, 1.5}, {0, 0, 0, NAN});
  EXPECT_DOUBLE_EQ(relative_l2(rung, ref).value, 1.0);
}

TEST(AccuracyMetrics, RelativeL2ResamplesTheRungAtTheNearestTime) {
  // ref at t = 0, 1, 2 with vy = 1, 2, 2 (one bin). The rung is sampled at 0, 0.5, 1.5, 2.25 with
  // vy = 1, 5, 7, 2. Nearest: t = 0 → 0 (1); t = 1 → 0.5 (a tie with 1.5, the earlier wins: 5);
  // t = 2 → 2.25 (2). diff² = 0 + 9 + 0 = 9, ref² = 1 + 4 + 4 = 9 → e = 1.
  const auto ref = field({0, 1, 2}, {0.5}, {1, 2, 2});
  const auto rung = field({0, 0.5, 1.5, 2.25}, {0.5}, {1, 5, 7, 2});
  EXPECT_DOUBLE_EQ(relative_l2(rung, ref).value, 1.0);
}

TEST(AccuracyMetrics, RelativeL2OnlyOverTheCommonTimeRange) {
  // The rung stops at t = 1 (interval 1, so its record reaches 1.5): ref samples 2 and 3 are left out.
  // Cells t = 0, 1: ref 1, 1; rung 1, 2 → diff² = 1, ref² = 2 → e = sqrt(1/2).
  const auto ref = field({0, 1, 2, 3}, {0.5}, {1, 1, 100, 100});
  const auto rung = field({0, 1}, {0.5}, {1, 2});
  EXPECT_DOUBLE_EQ(relative_l2(rung, ref).value, std::sqrt(0.5));
  EXPECT_FALSE(relative_l2(field({0}, {0.5, 1.5}, {1, 1}), ref).resolved);  // different bins
}

DrainMeasures measures(double rate, double speed, double phi) {
  DrainMeasures d;
  d.discharge.valid = true;
  d.discharge.rate_per_s = rate;
  d.discharge.rate_err_per_s = 1;
  d.waves.speed_m_per_s = speed > 0 ? Measured::of(speed, 1) : Measured::unresolved("no fronts");
  d.waves.frequency_hz = Measured::unresolved("too few passages");
  d.bulk_phi = Measured::of(phi, 0.001);
  d.field = field({0}, {0.5}, {1});
  return d;
}

TEST(AccuracyMetrics, VerdictUsesTheAllowedErrors) {
  const DrainMeasures ref = measures(100, 300, 0.80);
  // 1% in discharge (allowed 2%), 3% in speed (5%), 0.5% in phi (1%): within. Frequency is unresolved
  // in both, so it is not judged.
  RungErrors e = compare(measures(101, 309, 0.804), ref);
  EXPECT_TRUE(e.within_allowed);
  EXPECT_NEAR(e.metric[static_cast<int>(Metric::DischargeRate)].value, 0.01, 1e-12);
  EXPECT_FALSE(e.metric[static_cast<int>(Metric::WaveFrequency)].resolved);
  // 3% in discharge: outside.
  e = compare(measures(103, 300, 0.80), ref);
  EXPECT_FALSE(e.within_allowed);
  ASSERT_EQ(e.outside.size(), 1u);
  EXPECT_NE(e.outside[0].find("discharge_rate"), std::string::npos);
  // The reference resolves the speed and the rung does not: the rung lost it, outside.
  e = compare(measures(100, 0, 0.80), ref);
  EXPECT_FALSE(e.within_allowed);
  EXPECT_EQ(allowed_error(Metric::DischargeRate).allowed_relative_error, 0.02);
  EXPECT_EQ(allowed_error(Metric::WaveSpeed).allowed_relative_error, 0.05);
  EXPECT_TRUE(std::isnan(allowed_error(Metric::SpacetimeL2).allowed_relative_error));
}

TEST(AccuracyMetrics, SpeedupIsTheMedianOfTheWindowRatios) {
  // Windows of 1, 1, 1 and 10 s (one stalled) against 0.5 s each: ratios 2, 2, 2, 20 → median 2,
  // where the ratio of the totals would say 13 / 2 = 6.5.
  DrainRun ref, rung;
  ref.window_wall_s = {1, 1, 1, 10};
  rung.window_wall_s = {0.5, 0.5, 0.5, 0.5};
  EXPECT_DOUBLE_EQ(window_median_speedup(ref, rung), 2.0);
  rung.window_wall_s = {0.5, 0.25, 1};  // ratios 2, 4, 1 → 2 (only the common windows)
  EXPECT_DOUBLE_EQ(window_median_speedup(ref, rung), 2.0);
  EXPECT_TRUE(std::isnan(window_median_speedup(ref, DrainRun{})));
}

TEST(AccuracyRungs, SelectionKeepsTheReferenceFirst) {
  const auto r = select_rungs("2d,replica");
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0].name, "reference");
  EXPECT_EQ(r[1].name, "replica");
  EXPECT_TRUE(r[1].perturbed_start);
  EXPECT_EQ(r[2].name, "2d");
  EXPECT_EQ(select_rungs("").size(), rung_table().size());
  try {
    select_rungs("reference,3d");
    FAIL() << "an unknown rung must be refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("unknown rung '3d'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("contact_dt+mixed"), std::string::npos) << e.what();
  }
}

TEST(AccuracyRungs, OverridesReplaceTheReferenceKeys) {
  Rung all;
  for (const auto& r : rung_table())
    if (r.name == "all") all = r;
  const auto o = full_overrides(all);
  EXPECT_EQ(o, (std::vector<std::string>{"model.dimension=2d", "model.precision=mixed", "time.dt_rule=contact"}));
  EXPECT_EQ(overrides_as_toml({"model.dimension=2d", "time.dt_rule=contact", "time.dt_contact_fraction=0.03"}),
            "[model]\ndimension = \"2d\"\n[time]\ndt_rule = \"contact\"\ndt_contact_fraction = 0.03\n");
}

TEST(ScatterPlot, LogAxesPlaceMarkersAndZeros) {
  render::LogLogPlot p;
  render::PlotSeries s;
  s.label = "discharge";
  s.color = {10, 200, 30};
  s.points = {{1.0, 0.0}, {4.0, 0.01}};
  s.bound_y = 0.02;
  p.series.push_back(s);
  p.guides = {{1.0, "reference"}, {4.0, "2d"}};
  render::DrawList d;
  const render::LogLogFrame f = render::build_log_log_plot(p, 800, 500, &d);
  // x spans [1/1.25, 4 × 1.25] in log10; y whole decades around 0.01 and 0.02, and one more below for
  // the zero: [1e-3, 1e-1].
  EXPECT_NEAR(f.log_x0, std::log10(0.8), 1e-12);
  EXPECT_NEAR(f.log_x1, std::log10(5.0), 1e-12);
  EXPECT_DOUBLE_EQ(f.log_y0, -3);
  EXPECT_DOUBLE_EQ(f.log_y1, -1);
  EXPECT_DOUBLE_EQ(f.px_y(0.0), f.area.y0);  // an error of 0 sits on the bottom axis
  EXPECT_DOUBLE_EQ(f.px_y(0.1), f.area.y1);
  // The marker of (4, 0.01) is painted at its pixel (one series: no sideways nudge).
  const int i = static_cast<int>(f.px_x(4.0)), j = static_cast<int>(f.px_y(0.01)) + 1;
  EXPECT_EQ(d.canvas.get(i, j), s.color);
  // Guide labels and the bound's dashes are there.
  int labels = 0;
  for (const auto& t : d.texts) labels += t.text == "reference" || t.text == "2d";
  EXPECT_EQ(labels, 2);
}

}  // namespace
