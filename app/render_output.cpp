#include "app/render_output.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "analysis/derived.h"
#include "render/from_analysis.h"

namespace silo::app {

render::RenderOptions render_options(const Scene& scene) {
  render::RenderOptions opt;
  opt.width_px = scene.output.frame_width_px;
  opt.height_px = scene.output.frame_height_px;
  opt.png = scene.output.png;
  opt.mp4 = scene.output.movie;
  opt.fps = scene.output.movie_fps;
  opt.crf = scene.output.movie_crf;
  opt.preset = scene.output.movie_preset;
  opt.movie_comment = movie_comment(scene);
  opt.spacetime_width_px = std::max(640, scene.output.frame_width_px);
  opt.spacetime_height_px = std::max(360, scene.output.frame_height_px);
  if (scene.render.zoom_m.size() == 4)
    opt.zoom = render::WindowM{scene.render.zoom_m[0], scene.render.zoom_m[1], scene.render.zoom_m[2], scene.render.zoom_m[3]};
  return opt;
}

double movie_simulated_s_per_movie_s(const Scene& scene) {
  const auto& o = scene.output;
  return o.frame_interval_s > 0 ? o.frame_interval_s * o.movie_fps : std::nan("");
}

std::string movie_comment(const Scene& scene) {
  const auto& o = scene.output;
  char b[320];
  const double pace = movie_simulated_s_per_movie_s(scene);
  if (std::isfinite(pace))
    std::snprintf(b, sizeof b, "silo: 1 s of movie = %.4g s simulated (%.4gx real time): a frame every %.4g s simulated at %d frames/s",
                  pace, pace, o.frame_interval_s, o.movie_fps);
  else
    std::snprintf(b, sizeof b, "silo: frames at output.frame_times_s only, %d frames/s: no even pace", o.movie_fps);
  std::string c = b;
  if (std::isfinite(pace) && !o.frame_times_s.empty())
    c += "; with " + std::to_string(o.frame_times_s.size()) + " extra frame(s) at output.frame_times_s";
  return c + "; scene " + scene.name;
}

double vy_range_m_per_s(const Scene& scene) {
  return scene.render.vy_range_m_per_s > 0 ? scene.render.vy_range_m_per_s : render::default_vy_range_m_per_s(scene.sim);
}

render::FrameLabels scene_labels(const Scene& scene) {
  render::FrameLabels l;
  l.gravity_g = scene.sim.gravity_g;
  l.youngs_modulus_pa = scene.sim.youngs_modulus_pa;
  l.outlet_width_m = scene.sim.outlet_width_m;
  l.gamma = analysis::derived(scene.sim).gamma;
  l.title = scene.name;
  return l;
}

namespace {
// x rounded up to 1, 2 or 5 × 10^k.
double nice_up(double x) {
  if (!(x > 0) || !std::isfinite(x)) return 1.0;
  const double p = std::pow(10.0, std::floor(std::log10(x)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= x * (1 - 1e-12)) return m * p;
  return 10 * p;
}

// A symmetric colour range from the data: the 98th percentile of |v| over the finite values, rounded
// up (so that a few extreme bins neither set the scale nor hide a weak signal).
double robust_range(const std::vector<double>& v) {
  std::vector<double> a;
  a.reserve(v.size());
  for (double x : v)
    if (std::isfinite(x)) a.push_back(std::abs(x));
  if (a.empty()) return 1.0;
  const std::size_t k = std::min(a.size() - 1, static_cast<std::size_t>(0.98 * static_cast<double>(a.size())));
  std::nth_element(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(k), a.end());
  return nice_up(a[k]);
}
}  // namespace

RenderOutput::RenderOutput(const Scene& scene, OutputDir& out, std::vector<double> heights_m, int first_frame_index)
    : scene_(scene),
      history_(heights_m),
      anomaly_history_(heights_m),
      baseline_(heights_m.size(), kAnomalyHalfWindowSamples),
      vy_range_(vy_range_m_per_s(scene)) {
  render::RenderOptions options = render_options(scene);
  options.first_frame_index = first_frame_index;
  sink_ = std::make_unique<render::RunRenderSink>(out.path(), options);
}

void RenderOutput::add_columns(const Frame& f) {
  std::vector<double> delayed, base, residual;
  for (const auto& c : f.columns) {
    history_.add(c);
    pending_times_.push_back(c.time_s);
    if (!baseline_.push(c.vy_m_per_s, delayed, base, residual)) continue;
    anomaly_history_.add(analysis::Column{pending_times_.front(), residual});
    pending_times_.pop_front();
  }
}

render::SpacetimeField RenderOutput::panel_field(bool anomaly) const {
  const SpacetimeHistory& h = anomaly ? anomaly_history_ : history_;
  render::SpacetimeField f;
  f.times_s = h.times_s();
  f.heights_m = h.heights_m();
  f.vy_m_per_s = h.vy_m_per_s();
  const double range = robust_range(f.vy_m_per_s);
  f.vmin_m_per_s = -range;
  f.vmax_m_per_s = range;
  f.quantity = anomaly ? "v_y − running median, ±P98" : "mean v_y, ±P98";
  f.t_axis_min_s = 0.0;
  f.t_axis_max_s = scene_.sim.drain_time_s;
  if (column_top_m_ > 0) f.h_axis_max_m = 1.05 * column_top_m_;
  return f;
}

// Every front of both reports as drawn: the flow waves' fronts tagged "F", the static front's "S"
// (the ids of summary.json's "waves" and "waves_static").
// A finished flow front is drawn only if its speed is that of the measured waves: within 30 % of the
// flow waves' speed c, or within two of its own errors of it. The flow tracker follows traces through
// the speckle, and many of its fronts lie at slopes no trace a person sees has (35–190 m/s beside
// c = 92 m/s on the paper scene at E = 1e5); drawn, they contradicted the measured c. Live fronts (the
// tracker's state now) and static fronts are all drawn, and so is every front while c is unresolved.
// The report keeps every front; the header counts those not drawn.
static bool drawn(const analysis::Front& f, const analysis::WaveReport& flow) {
  if (f.live || !flow.speed_m_per_s.resolved) return true;
  const double c = flow.speed_m_per_s.value;
  const double err = std::isfinite(f.speed_err_m_per_s) ? f.speed_err_m_per_s : 0.0;
  return std::abs(f.speed_m_per_s - c) <= std::max(0.3 * c, 2.0 * err);
}

std::vector<render::FrontMark> front_marks(const analysis::RunWaves& w, int* not_drawn) {
  std::vector<render::FrontMark> marks;
  int hidden = 0;
  for (const analysis::Front& f : w.flow.fronts) {
    if (drawn(f, w.flow)) marks.push_back(render::to_front_mark(f, "F"));
    else ++hidden;
  }
  for (const render::FrontMark& m : render::to_front_marks(w.static_front, "S")) marks.push_back(m);
  if (not_drawn) *not_drawn = hidden;
  return marks;
}

void mark_waves(const analysis::RunWaves& now, render::FrameInput* in) {
  render::set_wave_labels(now, &in->labels);
  in->fronts = front_marks(now, &in->labels.fronts_not_drawn);
}

void RenderOutput::consume(const Frame& f, const WaveTrackers& trackers) {
  add_columns(f);
  if (!f.draw || !f.snapshot) return;
  render::FrameInput in = render::make_frame_input(*f.snapshot, scene_.sim);
  in.time_s = f.time_s;
  in.vy_min_m_per_s = -vy_range_;
  in.vy_max_m_per_s = vy_range_;
  for (std::size_t i = 0; i < in.y_m.size(); ++i) column_top_m_ = std::max(column_top_m_, in.y_m[i] + in.radius_m[i]);
  in.spacetime = panel_field(scene_.render.spacetime_panel == SpacetimePanel::Anomaly);
  in.labels = scene_labels(scene_);
  // The tracker's state now: the running estimates with their errors (what summary.json will say at
  // the last frame), the live fronts and the finished ones.
  mark_waves(trackers.report(), &in);
  sink_->add_frame(std::move(in));
}

void RenderOutput::finish(const analysis::RunWaves& report) {
  // Both views of the whole run: raw vy (spacetime.png) and the anomaly (spacetime_anomaly.png).
  render::FrameLabels l = scene_labels(scene_);
  render::set_wave_labels(report, &l);
  const std::vector<render::FrontMark> marks = front_marks(report, &l.fronts_not_drawn);
  sink_->write_spacetime("spacetime_anomaly.png", panel_field(true), marks, l);
  sink_->finish(panel_field(false), marks, l);
}

}  // namespace silo::app
