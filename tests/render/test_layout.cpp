// Layout: default view of the filled column, strips, disc size, zoom, spacetime axes, frame schedule.
#include <gtest/gtest.h>

#include "render/demo/synthetic_scene.h"
#include "render/frame_renderer.h"
#include "render/layout.h"

using namespace silo::render;

TEST(Layout, PaperSiloAt1080pShowsDiscsAtLeastThreePixelsAcross) {
  // 30,000 discs of d = 1 m in a 63.1 m silo fill ~420 m (triangular lattice, 63 per row, 0.866 m rows).
  // One full-height strip would give ~1000 / 430 = 2.3 px per d; two strips side by side give ~4.5.
  FrameInput in;
  demo::make_synthetic_scene(&in, 30000, 1.0, 0.1);
  const Layout L = compute_layout(in, 1920, 1080);
  EXPECT_GE(L.silo.px_per_m * 1.0, 3.0);
  EXPECT_EQ(L.silo.strips.size(), 2u);
  // The strips together cover the filled column.
  EXPECT_LE(L.silo.strips.front().y0_m, 0.0);
  EXPECT_GE(L.silo.strips.back().y1_m, in.y_m.back());
  // Everything sits inside the frame, and the spacetime panel is right of the silo.
  for (const auto& s : L.silo.strips) {
    EXPECT_GE(s.px.x0, 0);
    EXPECT_LE(s.px.x1, 1920);
    EXPECT_GE(s.px.y0, 0);
    EXPECT_LE(s.px.y1, 1080);
  }
  EXPECT_GT(L.spacetime.px.x0, L.silo_bar.x1);
  EXPECT_LE(L.spacetime_bar.x1, 1920);
}

TEST(Layout, ZoomOnTheOutletIsOneStripAndMapsItsCorners) {
  FrameInput in;
  demo::make_synthetic_scene(&in, 3000, 1.0, 0.1);
  in.zoom = WindowM{20.0, -2.0, 43.0, 12.0};  // 23 m x 14 m around the 15 m outlet
  const Layout L = compute_layout(in, 1280, 720);
  ASSERT_EQ(L.silo.strips.size(), 1u);
  double px, py;
  ASSERT_TRUE(L.silo.to_pixel(20.0, -2.0, &px, &py));
  EXPECT_NEAR(px, L.silo.strips[0].px.x0, 1e-9);
  EXPECT_NEAR(py, L.silo.strips[0].px.y0, 1e-9);
  // Width-limited: ~0.42 x 1280 px less labels and bar (~145 px) for 23 m gives ~17 px per m,
  // far more than 3 px per d; the 14 m height alone would allow ~44 px per m.
  EXPECT_GT(L.silo.px_per_m, 12.0);
  EXPECT_LT(L.silo.px_per_m, 44.0);
}

TEST(Layout, SpacetimeAxisGrowsWithTimeUnlessFixed) {
  FrameInput in;
  in.spacetime.times_s = {0.0, 1.0, 2.0};
  in.spacetime.heights_m = {0.5, 1.5};
  in.spacetime.vy_m_per_s.assign(6, -0.5f);
  in.time_s = 2.5;
  Layout L = compute_layout(in, 800, 450);
  EXPECT_DOUBLE_EQ(L.spacetime.t1_s, 2.5);  // max(now, last sample)
  EXPECT_DOUBLE_EQ(L.spacetime.h0_m, 0.0);  // bin edges: 0.5 - 0.5
  EXPECT_DOUBLE_EQ(L.spacetime.h1_m, 2.0);
  EXPECT_DOUBLE_EQ(L.spacetime.vmin_m_per_s, -0.5);  // symmetric ±max|v|
  in.spacetime.t_axis_max_s = 30.0;
  L = compute_layout(in, 800, 450);
  EXPECT_DOUBLE_EQ(L.spacetime.t1_s, 30.0);
}

TEST(FrameSchedule, PeriodicAndExplicitTimes) {
  // Interval 0.5 s from 0 plus an explicit frame at 0.7 s; snapshots every 0.2 s.
  FrameSchedule s(0.5, {0.7});
  const double t[] = {0.0, 0.2, 0.4, 0.6, 0.8, 1.0, 1.2};
  const bool expected[] = {true, false, false, true, true, true, false};  // 0 | 0.5 | 0.7 | 1.0
  for (int i = 0; i < 7; ++i) EXPECT_EQ(s.due(t[i]), expected[i]) << "t = " << t[i];
}
