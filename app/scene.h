// Scene: everything a run needs, as read from a TOML scene file and --set options.
// The physics lives in sim::SimConfig; the rest says what to measure, draw and store.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "sim/config.h"

namespace silo::app {

struct OutputConfig {
  double sample_interval_s = 0.0;        // output.sample_interval_s (spacetime columns; 0 = from c0)
  double bin_height_m = 1.0;             // output.bin_height_m (spacetime height bins)
  double frame_interval_s = 0.1;         // output.frame_interval_s (frames for PNG/MP4/store; 0 = none)
  std::vector<double> frame_times_s;     // output.frame_times_s (extra frames at these simulated times)
  bool png = true;                       // output.png
  bool movie = true;                     // output.movie (H.264 MP4 through ffmpeg)
  int movie_fps = 20;                    // output.movie_fps (playback: frame_interval_s * movie_fps simulated s per movie s)
  int movie_crf = 20;                    // output.movie_crf (x264 quality 0-51, lower = better)
  std::string movie_preset = "veryfast"; // output.movie_preset (x264 speed preset)
  int frame_width_px = 1280;             // output.frame_width_px
  int frame_height_px = 720;             // output.frame_height_px
  bool store_frames = true;              // output.store_frames (positions and velocities in run.h5)
  bool vtk = true;                       // output.vtk (vtk/frame_NNNNNN.vtp, frames.pvd, spacetime.vti: ParaView, VisIt)
  bool lammps_dump = false;              // output.lammps_dump (frames.dump, a LAMMPS text dump: OVITO)
  double flush_interval_s = 2.0;         // output.flush_interval_s (wall-clock seconds between HDF5 flushes)
  double checkpoint_interval_s = 1.0;    // output.checkpoint_interval_s (simulated seconds)
};

// What the frames' spacetime panel shows: the field the tracker reads (vy minus its centred running
// median per bin, where the waves show), or raw mean vy (where the flowing zone dominates).
enum class SpacetimePanel { Anomaly, Vy };

struct RenderConfig {
  double vy_range_m_per_s = 0.0;         // render.vy_range_m_per_s (colour range +-; 0 = from the scene)
  SpacetimePanel spacetime_panel = SpacetimePanel::Anomaly;  // render.spacetime_panel
  std::vector<double> zoom_m;            // render.zoom_m = [x0, y0, x1, y1] (empty = the filled column)
};

struct Scene {
  std::string name = "default";          // name
  std::string description;               // description
  std::string source = "(built-in default)";  // where it was read from (not a key)
  // The scene a file inherits its unset keys from (not a key of the resolved scene): "default" (the
  // built-in default scene; a file that names none), "paper", or the path of another scene file as
  // the file wrote it. Empty for the built-in default itself and for a run's stored /scene.
  std::string base;
  bool base_named = false;               // the file named its base (base = "..."), not inherited by default
  // Where each key's value came from, by full key name: "--set E=1e6", a file's path, "built-in default",
  // "base paper", a run.h5 path. Errors and `silo scene show` name it.
  std::map<std::string, std::string> origin;
  sim::SimConfig sim;
  OutputConfig output;
  RenderConfig render;
};

}  // namespace silo::app
