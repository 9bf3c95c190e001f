// f3d-style image tests: fixed small scenes compared with tests/render/baselines/*.png.
// Tolerance: a pixel differs when a channel moves by more than 12 levels; the share of differing
// pixels may not exceed the stated threshold (text anti-aliasing is the only expected source).
#include <gtest/gtest.h>

#include "image_compare.h"
#include "render/demo/synthetic_scene.h"
#include "render/frame_renderer.h"

using namespace silo::render;

TEST(Baseline, SmallFrame) {
  FrameInput in;
  in.width_m = 20.0;
  in.height_m = 200.0;
  in.outlet_width_m = 5.0;
  demo::make_synthetic_scene(&in, 1200, 3.0, 0.05, 1.0, {0.4, 1.2, 20.0, 0.5});
  in.spacetime.t_axis_max_s = 5.0;
  in.labels.title = "baseline";
  FrameRenderer r(480, 270);
  RgbImage img;
  r.render(in, &img);
  const auto res = test::compare_with_baseline(img, "small_frame", 0.005);
  EXPECT_TRUE(res.pass) << res.message;
  std::printf("%s\n", res.message.c_str());
}

TEST(Baseline, OutletZoom) {
  FrameInput in;
  in.width_m = 20.0;
  in.height_m = 200.0;
  in.outlet_width_m = 5.0;
  demo::make_synthetic_scene(&in, 400, 1.0, 0.05, 1.0, {0.4, 1.2, 20.0, 0.5});
  in.zoom = WindowM{4.0, -2.0, 16.0, 8.0};
  FrameRenderer r(400, 240);
  RgbImage img;
  r.render(in, &img);
  const auto res = test::compare_with_baseline(img, "outlet_zoom", 0.005);
  EXPECT_TRUE(res.pass) << res.message;
  std::printf("%s\n", res.message.c_str());
}

TEST(Baseline, WholeRunSpacetime) {
  FrameInput in;
  in.width_m = 20.0;
  demo::make_synthetic_scene(&in, 1500, 6.0, 0.05, 1.0, {0.4, 1.2, 30.0, 0.5});
  FrameRenderer r(480, 270);
  RgbImage img;
  r.render_spacetime(in.spacetime, in.fronts, in.labels, &img);
  const auto res = test::compare_with_baseline(img, "whole_run_spacetime", 0.005);
  EXPECT_TRUE(res.pass) << res.message;
  std::printf("%s\n", res.message.c_str());
}
