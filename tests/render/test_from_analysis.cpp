// Adapters from analysis results: a live front is marked at its fitted height now, unresolved stays NaN.
#include <gtest/gtest.h>

#include <cmath>

#include "render/from_analysis.h"
#include "sim/config.h"
#include "sim/snapshot.h"

using namespace silo;

TEST(FromAnalysis, FrontsAndLabels) {
  analysis::Front f;
  f.id = 7;
  f.live = true;
  f.birth_time_s = 2.0;
  f.birth_height_m = 10.0;
  f.speed_m_per_s = 5.0;
  f.speed_err_m_per_s = 0.2;
  f.death_time_s = 4.0;
  const render::FrontMark m = render::to_front_mark(f);
  EXPECT_EQ(m.id, 7);
  EXPECT_TRUE(m.live);
  EXPECT_DOUBLE_EQ(m.current_height_m, 20.0);  // 10 m + 5 m/s × (4 s − 2 s)
  EXPECT_DOUBLE_EQ(m.last_time_s, 4.0);
  f.live = false;
  EXPECT_TRUE(std::isnan(render::to_front_mark(f).current_height_m));

  analysis::WaveReport r;
  r.speed_m_per_s = analysis::Measured::of(30.0, 0.5);
  r.frequency_hz = analysis::Measured::unresolved("too few fronts");
  render::FrameLabels l;
  render::set_wave_labels(r, &l);
  EXPECT_DOUBLE_EQ(l.speed_m_per_s, 30.0);
  EXPECT_DOUBLE_EQ(l.speed_err_m_per_s, 0.5);
  EXPECT_TRUE(std::isnan(l.frequency_hz));
}

TEST(FrameInputFromScene, SnapshotAndSceneFillTheFrame) {
  sim::SimConfig cfg;  // paper default: G = 1, D = 15 m, W = 63.1 m, d = 1 m
  sim::Snapshot snap;
  snap.time_s = 1.5;
  snap.x = {1.0, 2.0};
  snap.y = {3.0, 4.0};
  snap.vy = {-0.5, 0.25};
  const render::FrameInput in = render::make_frame_input(snap, cfg);
  EXPECT_DOUBLE_EQ(in.time_s, 1.5);
  ASSERT_EQ(in.size(), 2u);
  EXPECT_DOUBLE_EQ(in.vy_m_per_s[1], 0.25);
  EXPECT_EQ(in.radius_m, (std::vector<double>{0.5, 0.5}));  // no radii in the snapshot -> d / 2
  EXPECT_DOUBLE_EQ(in.vy_max_m_per_s, 2.0);                  // the reference silo's range
  EXPECT_DOUBLE_EQ(in.labels.outlet_width_m, 15.0);
  // G = 4: sqrt(4) × 2 m/s = 4 m/s, rounded up to 5 m/s in the 1-2-5 series.
  cfg.gravity_g = 4.0;
  EXPECT_DOUBLE_EQ(render::default_vy_range_m_per_s(cfg), 5.0);
}
