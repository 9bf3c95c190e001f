// GuiWindow: the `silo gui` window. GLFW + Dear ImGui 1.86 (stock glfw/opengl3 backends from libimgui.a).
//
// Left: the newest frame image the app hands over in GuiControls::poll (the same RGB frame render/
// draws headless: pseudoimage, spacetime panel, fronts), scaled to fit. Right: controls (play, pause,
// step, open outlet, G and E live, colour range, zoom, export PNG) and the tracker's numbers.
// Keys (outside text fields): space = play/pause, S = step, O = open the outlet, Esc = close.
// The window owns no simulation state: every control is a GuiControls callback.
//
// Threading: create, call frame() and destroy on one thread (GLFW wants the main thread).
// Scripted input (script()) replaces the mouse for a frame at a time: a test or a demo can click a
// named widget and the real ImGui widget code runs, exactly as for a user's click.
#pragma once
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "app/gui/gui_controls.h"
#include "render/image.h"

namespace silo::gui {

/// Window creation options.
struct GuiOptions {
  int width_px = 1280;         ///< window size
  int height_px = 800;
  std::string title = "silo";  ///< window title
  bool vsync = true;           ///< swap interval 1 (false: as fast as possible, for tests)
};

/// A rectangle in window pixels (origin top left).
struct ScreenRect {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

/// Scripted mouse input, consumed one step per frame.
class ScriptedInput {
 public:
  /// Press and release the left button at a point of a named widget (fx, fy: fractions of its rect).
  void click(const std::string& widget, float fx = 0.5f, float fy = 0.5f);
  /// Press and release a key (a GLFW key code, e.g. GLFW_KEY_SPACE = 32, GLFW_KEY_S = 83).
  void key(int glfw_key);
  /// Leave the mouse alone for n frames.
  void idle(int frames);
  /// True if steps remain.
  bool busy() const { return !steps_.empty(); }

 private:
  friend class GuiWindow;
  struct Step {
    std::string widget;  // empty = no override this frame
    float fx = 0.5f, fy = 0.5f;
    bool down = false;  // mouse button (or, with key >= 0, the key) pressed during the step
    int key = -1;       // >= 0: a GLFW key code to press or release instead of using the mouse
  };
  std::deque<Step> steps_;
};

/// The window; see the file comment.
class GuiWindow {
 public:
  /// Open the window. Throws std::runtime_error with a one-line reason if there is no display or GL fails.
  explicit GuiWindow(GuiControls controls, GuiOptions options = {});
  ~GuiWindow();
  GuiWindow(const GuiWindow&) = delete;
  GuiWindow& operator=(const GuiWindow&) = delete;

  /// Poll events, ask the app for a new frame, draw, swap. Returns false once the window was closed
  /// (on_quit has then been called, once).
  bool frame();
  /// frame() until the window is closed.
  void run();
  /// Close the window at the next frame (as if the user clicked the close button).
  void request_close();

  /// Scripted mouse input for the coming frames.
  ScriptedInput& script() { return script_; }
  /// Where a named widget ("Play", "Pause", "Step", "Open outlet", "G", "E", "vy min", "vy max",
  /// "Zoom", "Zoom centre", "Export PNG", "image") was drawn in the last frame.
  std::optional<ScreenRect> widget_rect(const std::string& name) const;
  /// The last drawn window contents (read back before the swap), top-down RGB.
  const render::RgbImage& last_capture() const { return capture_; }
  /// Read the window back after each frame into last_capture() (off by default: it costs a glReadPixels).
  void set_capture(bool on) { capture_on_ = on; }
  /// The current widget values.
  const GuiValues& values() const { return values_; }
  /// The GL renderer string of the window's context (e.g. "llvmpipe (LLVM 15.0.6, 256 bits)").
  std::string gl_renderer() const;

 private:
  struct Impl;
  void draw_panel();
  void draw_image();
  void track(const std::string& name, float frame_width_px = 0);

  std::unique_ptr<Impl> impl_;
  GuiControls controls_;
  GuiValues values_;
  GuiReadout readout_;
  ScriptedInput script_;
  std::map<std::string, ScreenRect> rects_;
  render::RgbImage image_;
  render::RgbImage capture_;
  bool capture_on_ = false;
  bool closed_ = false;
  std::string status_;
};

}  // namespace silo::gui
