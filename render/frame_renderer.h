// FrameRenderer: the headless pipeline in one object, for the app's render thread, `silo render`, the
// GUI and the tests: FrameInput in, RGB image out. Everything is drawn on the CPU (discs and fields in
// raster.h, lines in line_raster.h, text in text_raster.h); the VTK overlay is kept as a choice. Also the whole-run
// spacetime image and the frame schedule (frame interval and/or explicit simulated times).
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "render/draw_list.h"
#include "render/frame_builder.h"
#include "render/frame_input.h"
#include "render/image.h"
#include "render/layout.h"

namespace silo::render {

class OffscreenContext;
class SceneDrawer;
class TextRasterizer;

// Who draws the lines and text over the CPU canvas.
enum class Overlay {
  cpu,  // line_raster + text_raster straight into the canvas: no GL at all (the default, ~10x cheaper)
  vtk,  // VTK line and text actors in an OSMesa context, composited over the canvas (the old path, kept
        // to measure against and to check that both put every mark in the same place)
};

class FrameRenderer {
 public:
  // A renderer for width x height frames; Overlay::vtk creates an OSMesa context (throws
  // std::runtime_error on failure), Overlay::cpu needs only the fonts (text_raster.h).
  FrameRenderer(int width_px, int height_px, Overlay overlay = Overlay::cpu);
  ~FrameRenderer();
  // Draws the movie frame for in into out (resized as needed); returns the layout used.
  Layout render(const FrameInput& in, RgbImage* out, FramePhases* phases = nullptr);
  // Draws the whole-run spacetime diagram into out.
  Layout render_spacetime(const SpacetimeField& field, const std::vector<FrontMark>& fronts,
                          const FrameLabels& labels, RgbImage* out);
  // Changes the frame size.
  void resize(int width_px, int height_px);
  int width() const { return w_; }
  int height() const { return h_; }

 private:
  void overlay_and_copy(RgbImage* out, FramePhases* phases);
  int w_, h_;
  Overlay overlay_;
  DrawList list_;
  std::unique_ptr<TextRasterizer> text_;    // cpu
  std::unique_ptr<OffscreenContext> ctx_;   // vtk
  std::unique_ptr<SceneDrawer> drawer_;     // vtk
};

// The canvas (rows bottom to top) as a top-down image.
void canvas_to_image(const Canvas& c, RgbImage* out);

// Renders the whole-run spacetime diagram (field, axes, colour bar, fitted front lines) to a PNG.
bool write_spacetime_png(const std::string& path, const SpacetimeField& field, const std::vector<FrontMark>& fronts,
                         const FrameLabels& labels, int width_px, int height_px, std::string* error = nullptr);

// Which simulated times get a frame: every interval_s (from start_s), plus any explicit times.
// due(t) is called with increasing t (e.g. every published snapshot) and returns true once for the first
// t at or after each scheduled time.
class FrameSchedule {
 public:
  // interval_s <= 0 disables the periodic frames; times_s are extra frame times (any order).
  FrameSchedule(double interval_s, std::vector<double> times_s = {}, double start_s = 0.0);
  // True if a frame should be drawn at time t (consumes every scheduled time <= t).
  bool due(double t_s);

 private:
  double interval_s_, next_periodic_s_;
  std::vector<double> times_s_;  // sorted, pending
  std::size_t next_time_ = 0;
};

}  // namespace silo::render
