// GuiControls: everything the window needs from the app, as values and callbacks, so that app/gui/
// never includes the engine, the analysis or the renderer (only the plain RgbImage it displays).
// The app fills the callbacks; an unset callback hides or disables its control.
#pragma once
#include <cmath>
#include <cstdio>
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
  // The same live numbers as `silo run` (its trackers, its discharge fit), each NaN with a reason until
  // it can be measured. The flow waves (the paper's c, f, λ):
  double wave_speed_m_per_s = kNaN;       ///< flow-wave speed (NaN = unresolved)
  double wave_speed_err_m_per_s = kNaN;
  std::string wave_speed_reason = "outlet not open";
  double frequency_hz = kNaN;             ///< flow-wave frequency
  double frequency_err_hz = kNaN;
  std::string frequency_reason = "outlet not open";
  double wavelength_m = kNaN;             ///< flow-wave wavelength
  double wavelength_err_m = kNaN;
  std::string wavelength_reason = "outlet not open";
  int fronts = 0;                         ///< confirmed flow-wave fronts so far
  int fronts_live = 0;                    ///< of which still live
  // The opening front and the static-packing traces:
  double static_speed_m_per_s = kNaN;     ///< static-front speed
  double static_speed_err_m_per_s = kNaN;
  std::string static_speed_reason = "outlet not open";
  int static_fronts = 0;                  ///< confirmed static fronts so far
  // The discharge (analysis::fit_discharge on the exit times, from the opening):
  double discharge_rate_per_s = kNaN;     ///< particles per second through the outlet
  double discharge_rate_err_per_s = kNaN;
  std::string discharge_reason = "outlet not open";
  std::string message;                    ///< one status line from the app (errors, notes)
};

/// "v +/- e unit", "v unit" without an error, or "unresolved (reason)": how the window (and the scripted
/// run's report line) shows a readout number.
inline std::string measured_text(double value, double error, const char* unit, const std::string& reason = "") {
  if (!std::isfinite(value)) return reason.empty() ? "unresolved" : "unresolved (" + reason + ")";
  char text[96];
  if (std::isfinite(error))
    std::snprintf(text, sizeof text, "%.4g +/- %.2g %s", value, error, unit);
  else
    std::snprintf(text, sizeof text, "%.4g %s", value, unit);
  return text;
}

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
