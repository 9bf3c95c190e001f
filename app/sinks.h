// The sinks a run writes to: the HDF5 store (run.h5) and, unless --no-render, the renderer
// (PNG frames, movie.mp4, the spacetime image) and the VTK files; the LAMMPS dump on request.
#pragma once
#include "app/output_dir.h"
#include "app/progress.h"
#include "app/run_consumer.h"
#include "app/scene.h"

namespace silo::app {

class RenderOutput;
// Adds the renderer unless --no-render or the scene draws nothing; returns it (nullptr if none). A
// renderer that cannot start (no OSMesa) is a warning, not a failure: the run still measures and stores.
RenderOutput* add_render_sink(RunConsumer& consumer, const Scene& scene, OutputDir& out, bool no_render, Progress& progress,
                              int first_frame_index = 0);

class VtkOutput;
// The files other programs open (docs/outputs.md): the VTK files (vtk/, frames.pvd, spacetime.vti) when
// output.vtk and not --no-render (a --no-render run writes run.h5 and summary.json only, as before; `silo
// render` writes them later), frames.dump when output.lammps_dump. resumed_frame_times_s (a resumed run):
// the times of the frames stored before the checkpoint, whose files are kept and continued.
struct ViewerSinks {
  VtkOutput* vtk = nullptr;
  bool lammps_dump = false;
};
ViewerSinks add_viewer_sinks(RunConsumer& consumer, const Scene& scene, OutputDir& out, bool no_render,
                             const std::vector<double>* resumed_frame_times_s = nullptr);

}  // namespace silo::app
