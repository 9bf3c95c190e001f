// silo render RUN.h5 --out DIR: the stored frames drawn again (PNG, movie, both spacetime images), no
// simulation. The stored spacetime columns are replayed through the same two wave trackers and the same
// renderer as silo run, each stored frame at its time with the columns sampled up to it. The trackers
// are causal and deterministic, so every frame shows what the run's frame showed: the panel, the running
// estimates and the live fronts (which run.h5 also keeps per frame, /frames/N/live_fronts).
#include <cstdio>
#include <limits>
#include <memory>

#include "app/commands.h"
#include "app/output_dir.h"
#include "app/render_output.h"
#include "app/run_consumer.h"
#include "app/scene_file.h"
#include "app/store/analysis_bridge.h"
#include "app/store/store_probe.h"
#include "app/store/store_reader.h"
#include "app/scene_file.h"
#include "app/scene_keys.h"
#include "app/sinks.h"
#include "app/store_output.h"
#include "app/vtk_output.h"

namespace silo::app {

int render_command(const GlobalOptions& g, const std::string& file, const std::string& out_dir,
                   const std::vector<std::string>& sets) {
  store::refuse_if_reading_crashes(file, store::read_for_render);  // damaged metadata can crash HDF5 (app/store/store_probe.h)
  store::StoreReader reader(file);
  if (!reader.written_by_silo()) throw std::runtime_error(file + ": not a silo run file (no /scene written by silo); nothing to render");
  Scene scene = scene_from_store(reader, file);
  // How to draw may change (frame size, panel, colour range, movie or not); what was simulated may not.
  for (const std::string& set : sets) {
    const std::string key = resolve_alias(set.substr(0, set.find('=')));
    if (key.rfind("output.", 0) != 0 && key.rfind("render.", 0) != 0)
      throw std::runtime_error("silo render --set " + set + ": only output.* and render.* keys change a drawing of a stored run");
    // The frames drawn are the stored ones, at the run's times: the movie's stated pace is the run's.
    if (key == "output.frame_interval_s" || key == "output.frame_times_s")
      throw std::runtime_error("silo render --set " + set + ": the stored frames are drawn, at the times the run stored them; " +
                               key + " would change nothing but the movie's stated pace (set it for a new run)");
    apply_override(scene, set);
  }
  validate_scene(scene);
  const auto frames = reader.list_frames();
  if (frames.empty()) throw std::runtime_error(file + ": holds no frames (/frames is empty; was output.store_frames off?)");
  const analysis::SpacetimeField field = store::to_field(reader.read_spacetime());
  OutputDir out(out_dir);
  RunConsumer consumer(scene, field.height_m);
  auto sink = std::make_unique<RenderOutput>(scene, out, field.height_m);
  RenderOutput* renderer = sink.get();
  consumer.add_sink(std::move(sink));
  // The VTK files (output.vtk, on unless --set output.vtk=false) and the LAMMPS dump (output.lammps_dump).
  const ViewerSinks viewers = add_viewer_sinks(consumer, scene, out, false);

  std::size_t next = 0;  // the next stored column to replay
  auto columns_until = [&](double t_s) {
    std::vector<analysis::Column> cs;
    while (next < field.n_times() && field.time_s[next] <= t_s + 1e-12) cs.push_back(field.column(next++));
    return cs;
  };
  for (const auto& info : frames) {
    Frame f;
    f.time_s = info.time_s;
    f.draw = true;
    f.snapshot = std::make_shared<const sim::Snapshot>(reader.read_frame(info.index));
    f.columns = columns_until(info.time_s);
    consumer.consume(f);
  }
  Frame rest;  // the columns after the last frame (the whole-run images show them)
  rest.final = true;
  rest.columns = columns_until(std::numeric_limits<double>::infinity());
  consumer.consume(rest);
  consumer.finish();
  out.commit_all();  // frames.pvd, spacetime.vti, frames.dump: from their temporary names

  if (!g.quiet) {
    const auto t = renderer->timings();
    std::printf("silo render: %zu frames from %s -> %s/ (median draw %.1f ms, PNG %.1f ms", frames.size(), file.c_str(),
                out.path().c_str(), t.draw_ms, t.png_ms);
    if (t.encoder_cpu_ms > 0) std::printf(", movie: pipe %.1f ms + ffmpeg CPU %.1f ms", t.mp4_ms, t.encoder_cpu_ms);
    if (viewers.vtk) std::printf("; frames.pvd + spacetime.vti, %.1f ms per VTP", 1e3 * viewers.vtk->frame_write_median_s());
    if (viewers.lammps_dump) std::printf("; frames.dump");
    std::printf(")\n");
    // Where a frame's drawing goes (render::FramePhases), for docs/render.md's table.
    std::printf("  draw per frame (medians, ms):");
    for (const auto& [name, ms] : t.phases.named()) std::printf(" %s %.2f", name, ms);
    std::printf("\n");
  }
  if (!renderer->error().empty()) {
    std::fprintf(stderr, "silo render: %s\n", renderer->error().c_str());
    return 3;
  }
  return 0;
}

}  // namespace silo::app
