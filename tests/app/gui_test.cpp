// The GUI window: refuses cleanly without a display; under Xvfb it opens, shows the app's frame image,
// and scripted clicks on the real ImGui widgets reach the app's callbacks.
// Run by CTest as `xvfb-run -a test_app_gui` (SILO_GUI_REQUIRE_DISPLAY=1 makes "no display" a failure).
#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <string>

#include "app/gui/display.h"
#include "app/gui/gui_window.h"

namespace silo::gui {
namespace {

// Runs a body with DISPLAY and WAYLAND_DISPLAY unset, restoring them afterwards.
template <class F>
void without_display(F body) {
  const char* x = std::getenv("DISPLAY");
  const char* w = std::getenv("WAYLAND_DISPLAY");
  const std::optional<std::string> saved_x = x ? std::optional<std::string>(x) : std::nullopt;
  const std::optional<std::string> saved_w = w ? std::optional<std::string>(w) : std::nullopt;
  unsetenv("DISPLAY");
  unsetenv("WAYLAND_DISPLAY");
  body();
  if (saved_x) setenv("DISPLAY", saved_x->c_str(), 1);
  if (saved_w) setenv("WAYLAND_DISPLAY", saved_w->c_str(), 1);
}

TEST(GuiDisplay, NoDisplayIsOneClearLine) {
  without_display([] {
    std::string why;
    EXPECT_FALSE(display_available(&why));
    EXPECT_NE(why.find("no display: DISPLAY is not set"), std::string::npos) << why;
    EXPECT_EQ(why.find('\n'), std::string::npos);  // one line
    try {
      GuiWindow window(GuiControls{});
      ADD_FAILURE() << "opened a window without a display";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), why);
    }
  });
}

TEST(GuiDisplay, UnreachableDisplayIsReported) {
  without_display([] {
    setenv("DISPLAY", ":4097", 1);  // no X server listens there
    std::string why;
    EXPECT_FALSE(display_available(&why));
    EXPECT_NE(why.find("cannot open display ':4097'"), std::string::npos) << why;
  });
}

// A synthetic "rendered frame": left half pure red, right half pure blue, 200 x 100.
render::RgbImage test_frame() {
  render::RgbImage image;
  image.resize(200, 100);
  for (int y = 0; y < 100; ++y)
    for (int x = 0; x < 200; ++x) {
      std::uint8_t* p = image.at(x, y);
      p[0] = x < 100 ? 255 : 0;
      p[2] = x < 100 ? 0 : 255;
    }
  return image;
}

// What the app side saw.
struct AppSide {
  int play = 0, pause = 0, step = 0, outlet = 0, quit = 0, exports = 0;
  double gravity_g = -1, modulus_pa = -1;
  std::string export_path;
  bool running = false, outlet_open = false;
  int polls = 0;
};

GuiControls controls_for(AppSide* app) {
  GuiControls c;
  c.on_play = [app] { ++app->play, app->running = true; };
  c.on_pause = [app] { ++app->pause, app->running = false; };
  c.on_step = [app] { ++app->step; };
  c.on_open_outlet = [app] { ++app->outlet, app->outlet_open = true; };
  c.on_gravity_g = [app](double g) { app->gravity_g = g; };
  c.on_youngs_modulus_pa = [app](double e) { app->modulus_pa = e; };
  c.on_export_png = [app](const std::string& path, std::string*) {
    ++app->exports, app->export_path = path;
    return true;
  };
  c.on_quit = [app] { ++app->quit; };
  c.poll = [app](render::RgbImage* image, GuiReadout* readout) {
    readout->running = app->running;
    readout->outlet_open = app->outlet_open;
    readout->wave_speed_m_per_s = 120.0;
    readout->fronts = 3;
    if (app->polls++ > 0) return false;  // one image is enough: it stays on the texture
    *image = test_frame();
    return true;
  };
  return c;
}

// One window for the whole suite (opening one costs about a second on llvmpipe); AppSide is reset per test.
class GuiWindowTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    std::string why;
    if (!display_available(&why)) return;
    GuiOptions options;
    options.width_px = 900;
    options.height_px = 600;
    options.vsync = false;
    app_ = AppSide{};  // a new window needs the image again (matters with --gtest_repeat)
    window_ = new GuiWindow(controls_for(&app_), options);
    window_->set_capture(true);
  }
  static void TearDownTestSuite() {
    delete window_;
    window_ = nullptr;
  }
  void SetUp() override {
    std::string why;
    if (!window_) {
      display_available(&why);
      if (std::getenv("SILO_GUI_REQUIRE_DISPLAY")) FAIL() << why;
      GTEST_SKIP() << why;
    }
    const int polls = app_.polls;
    app_ = AppSide{};
    app_.polls = polls;  // the image was delivered once and stays
    frames(3);
  }
  static void frames(int n) {
    for (int i = 0; i < n; ++i) ASSERT_TRUE(window_->frame());
  }
  // Click a widget and give ImGui the frames to see hover, press and release.
  static void click(const std::string& widget, float fx = 0.5f) {
    ASSERT_TRUE(window_->widget_rect(widget).has_value()) << widget;
    window_->script().click(widget, fx);
    while (window_->script().busy()) ASSERT_TRUE(window_->frame());
    frames(1);
  }
  static inline AppSide app_;
  static inline GuiWindow* window_ = nullptr;
};

// The frame image is on screen: sample the captured window at the centres of the image's two halves.
TEST_F(GuiWindowTest, ShowsTheAppsFrameImage) {
  const std::optional<ScreenRect> r = window_->widget_rect("image");
  ASSERT_TRUE(r.has_value());
  // The 200x100 frame is scaled to fit the view (2:1), so its rect is twice as wide as high.
  EXPECT_NEAR((r->x1 - r->x0) / (r->y1 - r->y0), 2.0, 0.05);
  const render::RgbImage& shot = window_->last_capture();
  ASSERT_EQ(shot.width, 900);
  ASSERT_EQ(shot.height, 600);
  const int y = static_cast<int>(0.5f * (r->y0 + r->y1));
  const std::uint8_t* left = shot.at(static_cast<int>(r->x0 + 0.25f * (r->x1 - r->x0)), y);
  const std::uint8_t* right = shot.at(static_cast<int>(r->x0 + 0.75f * (r->x1 - r->x0)), y);
  EXPECT_EQ(left[0], 255);
  EXPECT_EQ(left[2], 0);
  EXPECT_EQ(right[0], 0);
  EXPECT_EQ(right[2], 255);
  std::printf("GL renderer: %s\n", window_->gl_renderer().c_str());
}

// Play -> Pause -> Step -> Open outlet, each a scripted click on the real button. Buttons that do not
// apply are disabled: Pause while paused, Step while running, Open outlet once open.
TEST_F(GuiWindowTest, ScriptedButtonClicksReachTheApp) {
  click("Pause");  // paused at start: disabled, nothing happens
  EXPECT_EQ(app_.pause, 0);
  click("Play");
  EXPECT_EQ(app_.play, 1);
  click("Step");  // running: disabled
  EXPECT_EQ(app_.step, 0);
  click("Pause");
  EXPECT_EQ(app_.pause, 1);
  click("Step");
  EXPECT_EQ(app_.step, 1);
  click("Open outlet");
  EXPECT_EQ(app_.outlet, 1);
  click("Open outlet");  // now open: disabled
  EXPECT_EQ(app_.outlet, 1);
  click("Export PNG");
  EXPECT_EQ(app_.exports, 1);
  EXPECT_EQ(app_.export_path, "frame.png");
}

// Keys: space plays (paused at start), space again pauses (the app reports running in between),
// S steps while paused, O opens the outlet.
TEST_F(GuiWindowTest, KeyboardShortcuts) {
  auto press = [](int key) {
    window_->script().key(key);
    while (window_->script().busy()) ASSERT_TRUE(window_->frame());
    frames(1);
  };
  press(32);  // GLFW_KEY_SPACE
  EXPECT_EQ(app_.play, 1);
  press(32);
  EXPECT_EQ(app_.pause, 1);
  press(83);  // GLFW_KEY_S
  EXPECT_EQ(app_.step, 1);
  press(79);  // GLFW_KEY_O
  EXPECT_EQ(app_.outlet, 1);
}

// A click on a slider sets the value under the mouse: near the right end of G in [0.05, 5] gives
// nearly 5, near the left end nearly 0.05; the middle of the logarithmic E slider in [1e3, 1e9]
// gives about the geometric mean, sqrt(1e3 * 1e9) = 1e6 (within a factor 3 for the grab's width).
TEST_F(GuiWindowTest, ScriptedSliderClicksSetLiveParameters) {
  click("G", 0.99f);
  EXPECT_GT(app_.gravity_g, 4.5);
  EXPECT_LE(app_.gravity_g, 5.0);
  click("G", 0.01f);
  EXPECT_LT(app_.gravity_g, 0.5);
  EXPECT_GE(app_.gravity_g, 0.05);
  EXPECT_EQ(window_->values().gravity_g, app_.gravity_g);
  click("E", 0.5f);
  EXPECT_GT(app_.modulus_pa, 1e6 / 3);
  EXPECT_LT(app_.modulus_pa, 1e6 * 3);
}

// Closing: frame() returns false from then on and on_quit runs exactly once.
TEST(GuiWindowClose, CloseCallsQuitOnce) {
  std::string why;
  if (!display_available(&why)) {
    if (std::getenv("SILO_GUI_REQUIRE_DISPLAY")) FAIL() << why;
    GTEST_SKIP() << why;
  }
  AppSide app;
  GuiOptions options;
  options.width_px = 400;
  options.height_px = 300;
  options.vsync = false;
  GuiWindow window(controls_for(&app), options);
  EXPECT_TRUE(window.frame());
  window.request_close();
  EXPECT_FALSE(window.frame());
  EXPECT_FALSE(window.frame());
  EXPECT_EQ(app.quit, 1);
}

}  // namespace
}  // namespace silo::gui
