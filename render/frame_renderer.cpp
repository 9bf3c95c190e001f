#include "render/frame_renderer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "render/offscreen_context.h"
#include "render/png_io.h"
#include "render/scene_drawer.h"

namespace silo::render {

FrameRenderer::FrameRenderer(int width_px, int height_px)
    : ctx_(std::make_unique<OffscreenContext>(width_px, height_px)),
      drawer_(std::make_unique<SceneDrawer>(ctx_->renderer())) {
  drawer_->set_canvas_in_scene(false);  // GL draws lines and text only; the canvas is composited on the CPU
}

FrameRenderer::~FrameRenderer() {
  drawer_.reset();  // actors go before the context
  ctx_.reset();
}

void FrameRenderer::resize(int width_px, int height_px) { ctx_->resize(width_px, height_px); }

Layout FrameRenderer::render(const FrameInput& in, RgbImage* out) {
  Layout L = drawer_->draw_frame(in, ctx_->width(), ctx_->height());
  ctx_->render();
  ctx_->composite_over(drawer_->draw_list().canvas.rgb.data(), out);
  return L;
}

Layout FrameRenderer::render_spacetime(const SpacetimeField& field, const std::vector<FrontMark>& fronts,
                                       const FrameLabels& labels, RgbImage* out) {
  Layout L = drawer_->draw_spacetime(field, fronts, labels, ctx_->width(), ctx_->height());
  ctx_->render();
  ctx_->composite_over(drawer_->draw_list().canvas.rgb.data(), out);
  return L;
}

bool write_spacetime_png(const std::string& path, const SpacetimeField& field, const std::vector<FrontMark>& fronts,
                         const FrameLabels& labels, int width_px, int height_px, std::string* error) {
  try {
    FrameRenderer r(width_px, height_px);
    RgbImage img;
    r.render_spacetime(field, fronts, labels, &img);
    return write_png(path, img, error);
  } catch (const std::exception& e) {
    if (error) *error = e.what();
    return false;
  }
}

FrameSchedule::FrameSchedule(double interval_s, std::vector<double> times_s, double start_s)
    : interval_s_(interval_s), next_periodic_s_(start_s), times_s_(std::move(times_s)) {
  std::sort(times_s_.begin(), times_s_.end());
}

bool FrameSchedule::due(double t_s) {
  bool hit = false;
  // Periodic: frame k at start + k * interval; a late t consumes every missed k (one frame, not a burst).
  if (interval_s_ > 0 && t_s >= next_periodic_s_ - 1e-12 * std::max(1.0, std::abs(t_s))) {
    hit = true;
    const double k = std::floor((t_s - next_periodic_s_) / interval_s_ + 1e-9) + 1;
    next_periodic_s_ += k * interval_s_;
  }
  while (next_time_ < times_s_.size() && times_s_[next_time_] <= t_s) {
    hit = true;
    ++next_time_;
  }
  return hit;
}

}  // namespace silo::render
