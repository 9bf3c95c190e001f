// GuiControls: everything the window needs from the app, as values and callbacks, so that app/gui/
// never includes the engine, the analysis or the renderer (only the plain RgbImage it displays).
// The app fills the callbacks; an unset callback hides or disables its control.
#pragma once
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>

#include "render/image.h"

namespace silo::gui {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Run status and the tracker's numbers, shown read-only (the app refreshes them in poll()).
struct GuiReadout {
  double time_s = 0.0;                    ///< simulated time
  std::int64_t step = 0;                  ///< steps so far
  std::int64_t particles = 0;             ///< particles in the silo
  std::int64_t discharged = 0;            ///< particles that left
  bool running = false;                   ///< simulation advancing (play) or paused
  bool outlet_open = false;               ///< plug removed
  std::string phase;                      ///< e.g. "settling", "draining"
  double particle_steps_per_s = kNaN;     ///< engine throughput
  double wave_speed_m_per_s = kNaN;       ///< tracker: global front speed (NaN = unresolved)
  double wave_speed_err_m_per_s = kNaN;
  double frequency_hz = kNaN;             ///< tracker: front frequency
  double frequency_err_hz = kNaN;
  double wavelength_m = kNaN;             ///< tracker: wavelength
  double wavelength_err_m = kNaN;
  int fronts = 0;                         ///< confirmed fronts so far
  double discharge_rate_per_s = kNaN;     ///< particles per second through the outlet
  std::string message;                    ///< one status line from the app (errors, notes)
};

/// Values the user edits; `initial` sets the widgets at start, callbacks report every change.
struct GuiValues {
  double gravity_g = 1.0;                 ///< G in multiples of g
  double youngs_modulus_pa = 1e5;         ///< E
  double vy_min_m_per_s = -2.0;           ///< colour range of the discs
  double vy_max_m_per_s = 2.0;
  double zoom = 1.0;                      ///< 1 = the whole filled column, >1 magnifies
  double zoom_center_fraction = 0.5;      ///< centre of the zoom window, fraction of the column height
  std::string png_path = "frame.png";     ///< where Export PNG writes
};

/// The app's side of the window.
struct GuiControls {
  GuiValues initial;                                         ///< starting widget values
  double gravity_min_g = 0.05, gravity_max_g = 5.0;          ///< slider range of G
  double modulus_min_pa = 1e3, modulus_max_pa = 1e9;         ///< slider range of E (logarithmic)

  std::function<void()> on_play;                             ///< resume the simulation
  std::function<void()> on_pause;                            ///< pause it
  std::function<void()> on_step;                             ///< advance one frame interval while paused
  std::function<void()> on_open_outlet;                      ///< remove the plug
  std::function<void(double)> on_gravity_g;                  ///< new G (live)
  std::function<void(double)> on_youngs_modulus_pa;          ///< new E (live)
  std::function<void(double, double)> on_color_range;        ///< new (vy_min, vy_max), m/s
  std::function<void(double, double)> on_zoom;               ///< new (zoom, centre fraction)
  /// Write the current frame to `path`; return false and set *error on failure.
  std::function<bool(const std::string& path, std::string* error)> on_export_png;
  std::function<void()> on_quit;                             ///< the window was closed (called once)
  /// Called once per GUI frame: copy the newest frame into *image (return true) or leave it
  /// (return false: nothing new), and refresh *readout. Must not block.
  std::function<bool(render::RgbImage* image, GuiReadout* readout)> poll;
};

}  // namespace silo::gui
