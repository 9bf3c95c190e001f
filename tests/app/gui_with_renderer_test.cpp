// The window together with render/'s OSMesa FrameRenderer in one process, linked as the `silo`
// executable will be (libOSMesa first). The frame rendered headless must appear in the window: the
// mean colour of the displayed image equals the mean colour of the rendered RGB buffer (scaling with
// linear filtering preserves the mean up to edge effects of a pixel or two: tolerance 4 levels).
#include <gtest/gtest.h>

#include <array>
#include <cstdlib>
#include <thread>

#include "app/gui/display.h"
#include "app/gui/gui_window.h"
#include "render/demo/synthetic_scene.h"
#include "render/frame_renderer.h"

namespace silo::gui {
namespace {

std::array<double, 3> mean_rgb(const render::RgbImage& img, int x0, int y0, int x1, int y1) {
  std::array<double, 3> sum{0, 0, 0};
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x)
      for (int c = 0; c < 3; ++c) sum[c] += img.at(x, y)[c];
  const double n = static_cast<double>(x1 - x0) * (y1 - y0);
  return {sum[0] / n, sum[1] / n, sum[2] / n};
}

render::RgbImage render_frame(double t_s) {
  render::FrameRenderer renderer(480, 270);
  render::FrameInput in;
  render::demo::make_synthetic_scene(&in, 3000, t_s);
  render::RgbImage img;
  renderer.render(in, &img);
  return img;
}

void check_window_shows(const render::RgbImage& frame, bool render_again_in_thread) {
  std::string why;
  if (!display_available(&why)) {
    if (std::getenv("SILO_GUI_REQUIRE_DISPLAY")) FAIL() << why;
    GTEST_SKIP() << why;
  }
  render::RgbImage shown = frame;
  bool fresh = true;
  GuiControls controls;
  controls.poll = [&](render::RgbImage* image, GuiReadout*) {
    if (!fresh) return false;
    *image = shown;
    fresh = false;
    return true;
  };
  GuiOptions options;
  options.width_px = 900;
  options.height_px = 600;
  options.vsync = false;
  GuiWindow window(controls, options);
  window.set_capture(true);
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(window.frame());
  if (render_again_in_thread) {
    // The app's layout: the render thread owns the OSMesa context, the main thread the window.
    render::RgbImage second;
    std::thread worker([&] { second = render_frame(20.0); });
    for (int i = 0; i < 5; ++i) ASSERT_TRUE(window.frame());  // the window keeps drawing meanwhile
    worker.join();
    shown = second;
    fresh = true;
    for (int i = 0; i < 3; ++i) ASSERT_TRUE(window.frame());
  }
  const std::optional<ScreenRect> r = window.widget_rect("image");
  ASSERT_TRUE(r.has_value());
  // Skip a 2-pixel border (partly covered pixels at the rect's edges).
  const auto got = mean_rgb(window.last_capture(), static_cast<int>(r->x0) + 2, static_cast<int>(r->y0) + 2,
                            static_cast<int>(r->x1) - 2, static_cast<int>(r->y1) - 2);
  const auto want = mean_rgb(shown, 0, 0, shown.width, shown.height);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], 4.0) << "channel " << c;
  // And the frame is not blank: a silo full of coloured discs has some variation.
  EXPECT_GT(std::abs(want[0] - want[2]) + std::abs(want[1] - want[0]), 1.0);
}

TEST(GuiWithRenderer, OsmesaFrameAppearsInTheWindow) { check_window_shows(render_frame(10.0), false); }

TEST(GuiWithRenderer, RendererInAnotherThreadWhileTheWindowDraws) {
  check_window_shows(render_frame(10.0), true);
}

}  // namespace
}  // namespace silo::gui
