#include "render/frame_renderer.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <cmath>
#include <stdexcept>

#include "render/line_raster.h"
#include "render/offscreen_context.h"
#include "render/png_io.h"
#include "render/scene_drawer.h"
#include "render/text_raster.h"

namespace silo::render {

namespace {
using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }
}  // namespace

void canvas_to_image(const Canvas& c, RgbImage* out) {
  if (out->width != c.width || out->height != c.height) out->resize(c.width, c.height);
  const std::size_t row = static_cast<std::size_t>(c.width) * 3;
  for (int j = 0; j < c.height; ++j)
    std::memcpy(out->at(0, j), c.rgb.data() + static_cast<std::size_t>(c.height - 1 - j) * row, row);
}

FrameRenderer::FrameRenderer(int width_px, int height_px, Overlay overlay)
    : w_(width_px), h_(height_px), overlay_(overlay) {
  if (width_px <= 0 || height_px <= 0) throw std::runtime_error("FrameRenderer: size must be positive");
  if (overlay_ == Overlay::cpu) {
    text_ = std::make_unique<TextRasterizer>();
  } else {
    ctx_ = std::make_unique<OffscreenContext>(width_px, height_px);
    drawer_ = std::make_unique<SceneDrawer>(ctx_->renderer());
    drawer_->set_canvas_in_scene(false);  // GL draws lines and text only; the canvas is composited on the CPU
  }
}

FrameRenderer::~FrameRenderer() {
  drawer_.reset();  // actors go before the context
  ctx_.reset();
}

void FrameRenderer::resize(int width_px, int height_px) {
  w_ = width_px;
  h_ = height_px;
  if (ctx_) ctx_->resize(width_px, height_px);
}

void FrameRenderer::overlay_and_copy(RgbImage* out, FramePhases* phases) {
  auto t0 = Clock::now();
  double lines = 0, text = 0, image = 0;
  if (overlay_ == Overlay::cpu) {
    draw_lines(list_.lines, &list_.canvas);
    lines = ms_since(t0);
    t0 = Clock::now();
    text_->draw(list_.texts, &list_.canvas);
    text = ms_since(t0);
    t0 = Clock::now();
    canvas_to_image(list_.canvas, out);
    image = ms_since(t0);
  } else {
    drawer_->draw(list_);
    ctx_->render();
    lines = ms_since(t0);
    t0 = Clock::now();
    ctx_->composite_over(list_.canvas.rgb.data(), out);
    image = ms_since(t0);
  }
  if (phases) {
    phases->lines_ms = lines;
    phases->text_ms = text;
    phases->image_ms = image;
  }
}

Layout FrameRenderer::render(const FrameInput& in, RgbImage* out, FramePhases* phases) {
  Layout L = build_frame(in, w_, h_, &list_, phases);
  overlay_and_copy(out, phases);
  return L;
}

Layout FrameRenderer::render_spacetime(const SpacetimeField& field, const std::vector<FrontMark>& fronts,
                                       const FrameLabels& labels, RgbImage* out) {
  Layout L = build_spacetime_image(field, fronts, labels, w_, h_, &list_);
  overlay_and_copy(out, nullptr);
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
