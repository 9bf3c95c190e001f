// The sinks a run writes to: the HDF5 store (run.h5) and, unless --no-render, the renderer
// (PNG frames, movie.mp4, the spacetime image).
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

}  // namespace silo::app
