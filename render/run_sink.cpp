#include "render/run_sink.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "render/frame_renderer.h"
#include "render/mp4_writer.h"
#include "render/png_io.h"

namespace silo::render {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }
double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

bool parse_window(const std::string& text, WindowM* out) {
  WindowM w;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%lf,%lf,%lf,%lf%c", &w.x0_m, &w.y0_m, &w.x1_m, &w.y1_m, &tail) != 4) return false;
  if (!(w.x1_m > w.x0_m) || !(w.y1_m > w.y0_m)) return false;
  *out = w;
  return true;
}

RunRenderSink::RunRenderSink(const std::string& out_dir, const RenderOptions& opt)
    : out_dir_(out_dir), opt_(opt), renderer_(std::make_unique<FrameRenderer>(opt.width_px, opt.height_px)) {
  std::filesystem::create_directories(out_dir_);
  if (opt_.png) png_ = std::make_unique<PngWriter>((std::filesystem::path(out_dir_) / "frames").string(), "frame_", PngOptions{}, opt_.first_frame_index);
  if (opt_.mp4) {
    mp4_ = std::make_unique<Mp4Writer>();
    Mp4Options mo;
    mo.fps = opt_.fps;
    mo.crf = opt_.crf;
    mo.preset = opt_.preset;
    mo.comment = opt_.movie_comment;
    mo.threads = opt_.encoder_threads;
    // Written as movie.partial.mp4 and renamed when it closes valid: no half-written movie.mp4.
    if (!mp4_->open((std::filesystem::path(out_dir_) / "movie.partial.mp4").string(), opt_.width_px, opt_.height_px, mo)) {
      error_ += mp4_->error() + "\n";
      mp4_.reset();
    }
  }
}

RunRenderSink::~RunRenderSink() {
  if (mp4_) mp4_->close();
}

bool RunRenderSink::add_frame(FrameInput in) {
  if (opt_.zoom) in.zoom = opt_.zoom;
  auto t0 = Clock::now();
  renderer_->render(in, &image_);
  draw_ms_.push_back(ms_since(t0));
  bool ok = true;
  if (png_) {
    t0 = Clock::now();
    if (png_->write(image_).empty()) {
      error_ += png_->error() + "\n";
      ok = false;
    }
    png_ms_.push_back(ms_since(t0));
  }
  if (mp4_) {
    t0 = Clock::now();
    if (!mp4_->write(image_)) {
      error_ += mp4_->error() + "\n";
      mp4_.reset();
      ok = false;
    }
    mp4_ms_.push_back(ms_since(t0));
  }
  return ok;
}

bool RunRenderSink::finish(const SpacetimeField& field, const std::vector<FrontMark>& fronts,
                           const FrameLabels& labels) {
  bool ok = true;
  if (mp4_ && !mp4_->close()) {
    error_ += mp4_->error() + "\n";
    ok = false;
  } else if (mp4_) {
    std::error_code ec;
    std::filesystem::rename(std::filesystem::path(out_dir_) / "movie.partial.mp4", std::filesystem::path(out_dir_) / "movie.mp4", ec);
    if (ec) {
      error_ += "cannot rename movie.partial.mp4 to movie.mp4: " + ec.message() + "\n";
      ok = false;
    }
  }
  mp4_.reset();
  ok = write_spacetime("spacetime.png", field, fronts, labels) && ok;
  finished_ = true;
  return ok && error_.empty();
}

bool RunRenderSink::write_spacetime(const std::string& file_name, const SpacetimeField& field,
                                    const std::vector<FrontMark>& fronts, const FrameLabels& labels) {
  renderer_->resize(opt_.spacetime_width_px, opt_.spacetime_height_px);
  RgbImage img;
  renderer_->render_spacetime(field, fronts, labels, &img);
  std::string err;
  const bool ok = write_png((std::filesystem::path(out_dir_) / file_name).string(), img, &err);
  if (!ok) error_ += err + "\n";
  renderer_->resize(opt_.width_px, opt_.height_px);
  return ok;
}

RenderTimings RunRenderSink::timings() const {
  return {static_cast<int>(draw_ms_.size()), median(draw_ms_), median(png_ms_), median(mp4_ms_)};
}

}  // namespace silo::render
