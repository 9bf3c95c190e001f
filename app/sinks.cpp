#include "app/sinks.h"

#include "app/lammps_dump.h"
#include "app/render_output.h"
#include "app/vtk_output.h"

namespace silo::app {

RenderOutput* add_render_sink(RunConsumer& consumer, const Scene& scene, OutputDir& out, bool no_render, Progress& progress,
                              int first_frame_index) {
  if (no_render || !(scene.output.png || scene.output.movie)) return nullptr;
  try {
    auto r = std::make_unique<RenderOutput>(scene, out, consumer.trackers().flow.heights_m(), first_frame_index);
    RenderOutput* raw = r.get();
    consumer.add_sink(std::move(r));
    return raw;
  } catch (const std::exception& e) {
    progress.message(std::string("warning: rendering is off: ") + e.what());
    return nullptr;
  }
}

ViewerSinks add_viewer_sinks(RunConsumer& consumer, const Scene& scene, OutputDir& out, bool no_render,
                             const std::vector<double>* resumed_frame_times_s) {
  ViewerSinks v;
  const std::vector<double>& heights = consumer.trackers().flow.heights_m();
  if (scene.output.vtk && !no_render) {
    const std::vector<double> none;
    const std::vector<double>& kept = resumed_frame_times_s ? *resumed_frame_times_s : none;
    std::vector<PvdEntry> earlier = keep_vtk_frames(out.path(), kept);
    auto s = std::make_unique<VtkOutput>(out, heights, static_cast<int>(kept.size()), std::move(earlier));
    v.vtk = s.get();
    consumer.add_sink(std::move(s));
  }
  if (scene.output.lammps_dump) {
    consumer.add_sink(std::make_unique<LammpsDumpOutput>(
        scene, out, resumed_frame_times_s ? static_cast<int>(resumed_frame_times_s->size()) : -1));
    v.lammps_dump = true;
  }
  return v;
}

}  // namespace silo::app
