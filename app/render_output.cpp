#include "app/render_output.h"

#include <cmath>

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
  opt.spacetime_width_px = std::max(640, scene.output.frame_width_px);
  opt.spacetime_height_px = std::max(360, scene.output.frame_height_px);
  if (scene.render.zoom_m.size() == 4)
    opt.zoom = render::WindowM{scene.render.zoom_m[0], scene.render.zoom_m[1], scene.render.zoom_m[2], scene.render.zoom_m[3]};
  return opt;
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

RenderOutput::RenderOutput(const Scene& scene, OutputDir& out, std::vector<double> heights_m)
    : scene_(scene), history_(std::move(heights_m)), vy_range_(vy_range_m_per_s(scene)) {
  sink_ = std::make_unique<render::RunRenderSink>(out.path(), render_options(scene));
}

std::vector<render::FrontMark> front_marks(const analysis::RunWaves& w) {
  std::vector<render::FrontMark> marks = render::to_front_marks(w.flow, "F");
  for (const render::FrontMark& m : render::to_front_marks(w.static_front, "S")) marks.push_back(m);
  return marks;
}

void mark_waves(const analysis::RunWaves& now, render::FrameInput* in) {
  render::set_wave_labels(now, &in->labels);
  in->fronts = front_marks(now);
}

void RenderOutput::consume(const Frame& f, const WaveTrackers& trackers) {
  for (const auto& c : f.columns) history_.add(c);
  if (!f.draw || !f.snapshot) return;
  render::FrameInput in = render::make_frame_input(*f.snapshot, scene_.sim);
  in.time_s = f.time_s;
  in.vy_min_m_per_s = -vy_range_;
  in.vy_max_m_per_s = vy_range_;
  in.spacetime.times_s = history_.times_s();
  in.spacetime.heights_m = history_.heights_m();
  in.spacetime.vy_m_per_s = history_.vy_m_per_s();
  in.spacetime.vmin_m_per_s = -vy_range_;
  in.spacetime.vmax_m_per_s = vy_range_;
  in.spacetime.t_axis_min_s = 0.0;
  in.spacetime.t_axis_max_s = scene_.sim.drain_time_s;
  in.labels = scene_labels(scene_);
  // The tracker's state now: the running estimates with their errors (what summary.json will say at
  // the last frame), the live fronts and the finished ones.
  mark_waves(trackers.report(), &in);
  sink_->add_frame(std::move(in));
}

void RenderOutput::finish(const analysis::RunWaves& report) {
  render::SpacetimeField field;
  field.times_s = history_.times_s();
  field.heights_m = history_.heights_m();
  field.vy_m_per_s = history_.vy_m_per_s();
  field.vmin_m_per_s = -vy_range_;
  field.vmax_m_per_s = vy_range_;
  render::FrameLabels l = scene_labels(scene_);
  render::set_wave_labels(report, &l);
  sink_->finish(field, front_marks(report), l);
}

}  // namespace silo::app
