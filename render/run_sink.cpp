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
  FramePhases ph;
  renderer_->render(in, &image_, &ph);
  phases_.push_back(ph);
  auto t0 = Clock::now();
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
  if (mp4_) movie_frames_ = mp4_->frames();
  const bool closed = mp4_ && mp4_->close();
  if (mp4_) encoder_cpu_s_ = mp4_->encoder_cpu_s();
  if (mp4_ && !closed) {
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
  RenderTimings t;
  std::vector<double> draw;
  for (const FramePhases& p : phases_) draw.push_back(p.total_ms());
  t.frames = static_cast<int>(phases_.size());
  t.draw_ms = median(draw);
  auto phase = [&](double FramePhases::*m) {
    std::vector<double> v;
    for (const FramePhases& p : phases_) v.push_back(p.*m);
    return median(v);
  };
  for (double FramePhases::*m : {&FramePhases::discs_ms, &FramePhases::panel_ms, &FramePhases::marks_ms,
                                 &FramePhases::lines_ms, &FramePhases::text_ms, &FramePhases::image_ms})
    t.phases.*m = phase(m);
  t.png_ms = median(png_ms_);
  t.mp4_ms = median(mp4_ms_);
  t.encoder_cpu_ms = movie_frames_ > 0 ? 1e3 * encoder_cpu_s_ / movie_frames_ : 0.0;
  return t;
}

}  // namespace silo::render
