// summary.json: the record of a run, SI units in every key name.
#pragma once
#include <string>
#include <vector>

#include "analysis/discharge.h"
#include "analysis/packing.h"
#include "analysis/wave_report.h"
#include "app/output_dir.h"
#include "app/scene.h"
#include "sim/protocol.h"

namespace silo::app {

struct RunRecord {
  const Scene* scene = nullptr;
  sim::SettleResult settle;
  bool settled_from_cache = false;
  double settle_damping_per_s = 0;   // the drag the settle ran with (more than the scene's if a retry carried it)
  std::int64_t steps = 0;
  double simulated_s = 0, wall_s = 0, drain_wall_s = 0, particle_steps = 0;
  std::int64_t discharged = 0, particles_left = 0, frames_drawn = 0;
  double max_overlap_ratio = 0, sample_interval_s = 0;
  analysis::RateFit discharge;
  analysis::PackingStats packing_settled, packing_flow;
  analysis::RunWaves waves;          // the flow waves (summary "waves") and the static front ("waves_static")
  std::vector<std::string> warnings, outputs;
  std::string error;                 // the SimError that stopped the run, if any
  bool interrupted = false;
  int interrupt_signal = 0;
  bool interrupted_while_settling = false;  // the stop came before the outlet opened (nothing drained)
  double render_draw_median_s = 0, render_encode_median_s = 0, render_movie_median_s = 0;
  // The drawing's parts (render::FramePhases: discs, panel, marks, lines, text, image), medians, s;
  // and ffmpeg's CPU time per frame, s (0 = no movie).
  std::vector<std::pair<std::string, double>> render_phases_median_s;
  double render_encoder_cpu_per_frame_s = 0;
  double vtk_frame_write_median_s = 0;
  int sim_threads = 0;               // the simulation's threads at the end of the drain (0 = not recorded)
  std::string threads_choice;        // how they were chosen (app/run/thread_tuner.h), "" = the scene's run.threads  // one vtk/frame_NNNNNN.vtp (and frames.pvd), s; 0 = none written
  std::uint64_t state_hash = 0;
  std::int64_t resumed_from_step = -1;
};

void write_summary(OutputDir& out, const RunRecord& r);

// What a run's folder holds, for summary.json's "outputs": the files registered with `out` (run.h5,
// frames.pvd, spacetime.vti, frames.dump; present under their final or temporary name), those the
// renderer writes in place (movie.mp4, spacetime.png, spacetime_anomaly.png), the frame folders with their
// counts ("frames/ (N PNG)", "vtk/ (N VTP)") and summary.json. resumed: run.h5 was reopened in place.
std::vector<std::string> list_outputs(const OutputDir& out, bool resumed);
void print_run_summary(const RunRecord& r, const std::string& dir, bool quiet);

}  // namespace silo::app
