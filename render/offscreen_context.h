// OffscreenContext: "where it is drawn" for headless runs. An OSMesa core-profile context with its own
// RGBA buffer, wrapped by a vtkGenericOpenGLRenderWindow holding one vtkRenderer. No X server or
// DISPLAY is needed. Relies on the GL-loader shim in gl_shim.cpp (STACK.md finding 3).
// One context per thread at a time; the window makes it current before each render.
#pragma once
#include <memory>
#include <cstdint>
#include <string>

#include "render/image.h"

class vtkRenderer;
class vtkRenderWindow;

namespace silo::render {

class OffscreenContext {
 public:
  // Creates a width x height context; throws std::runtime_error if OSMesa or VTK cannot initialise.
  OffscreenContext(int width_px, int height_px);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  // Changes the frame size (reallocates the buffer).
  void resize(int width_px, int height_px);
  // Frame width in pixels.
  int width() const;
  // Frame height in pixels.
  int height() const;
  // The renderer to draw into (a SceneDrawer attaches here).
  vtkRenderer* renderer();
  // The VTK render window.
  vtkRenderWindow* window();
  // Renders the window and waits for the GL to finish.
  void render();
  // Copies the last rendered frame into out as top-down RGB8.
  void read(RgbImage* out) const;
  // Composites the last rendered frame (premultiplied RGBA over transparent black) over a bottom-up
  // RGB canvas of the same size, into out as top-down RGB8: out = frame.rgb + canvas * (1 - frame.a).
  void composite_over(const std::uint8_t* canvas_rgb_bottom_up, RgbImage* out) const;
  // GL_RENDERER string of the context (e.g. "llvmpipe (LLVM 15.0.6, 256 bits)").
  std::string gl_renderer() const;
  // GL_VERSION string of the context.
  std::string gl_version() const;

  struct Impl;  // opaque (public so the context's VTK callbacks can name it)

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace silo::render
