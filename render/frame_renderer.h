// FrameRenderer: the headless pipeline in one object (OffscreenContext + SceneDrawer), for the app's
// render thread, `silo render`, and the tests: FrameInput in, RGB image out. Also the whole-run
// spacetime image and the frame schedule (frame interval and/or explicit simulated times).
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "render/frame_input.h"
#include "render/image.h"
#include "render/layout.h"

namespace silo::render {

class OffscreenContext;
class SceneDrawer;

class FrameRenderer {
 public:
  // Creates the OSMesa context at width x height; throws std::runtime_error on failure.
  FrameRenderer(int width_px, int height_px);
  ~FrameRenderer();
  // Draws the movie frame for in into out (resized as needed); returns the layout used.
  Layout render(const FrameInput& in, RgbImage* out);
  // Draws the whole-run spacetime diagram into out.
  Layout render_spacetime(const SpacetimeField& field, const std::vector<FrontMark>& fronts,
                          const FrameLabels& labels, RgbImage* out);
  // Changes the frame size.
  void resize(int width_px, int height_px);
  // The underlying context (GL strings, direct access).
  OffscreenContext& context() { return *ctx_; }

 private:
  std::unique_ptr<OffscreenContext> ctx_;
  std::unique_ptr<SceneDrawer> drawer_;
};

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
