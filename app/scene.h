// Scene: everything a run needs, as read from a TOML scene file and --set options.
// The physics lives in sim::SimConfig; the rest says what to measure, draw and store.
#pragma once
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
  int movie_fps = 20;                    // output.movie_fps
  int frame_width_px = 1280;             // output.frame_width_px
  int frame_height_px = 720;             // output.frame_height_px
  bool store_frames = true;              // output.store_frames (positions and velocities in run.h5)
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
  sim::SimConfig sim;
  OutputConfig output;
  RenderConfig render;
};

}  // namespace silo::app
