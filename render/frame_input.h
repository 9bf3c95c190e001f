// FrameInput: everything one frame shows, as plain data the app fills (render never sees the engine).
// Units are SI throughout; NaN means "not known" wherever a field says so.
#pragma once
#include <cmath>
#include <cstdint>
#include <limits>
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace silo::sim {
struct Snapshot;
struct SimConfig;
}  // namespace silo::sim

namespace silo::render {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A rectangle in silo coordinates (x across, y up), metres.
struct WindowM {
  double x0_m = 0, y0_m = 0, x1_m = 0, y1_m = 0;
  double width_m() const { return x1_m - x0_m; }
  double height_m() const { return y1_m - y0_m; }
};

// One tracked wave front: the fitted line h(t) = birth_height_m + speed_m_per_s * (t - birth_time_s).
struct FrontMark {
  int id = 0;                              // stable front id (shown as "<tag_prefix><id>")
  std::string tag_prefix;                  // which report the id belongs to ("F" flow waves, "S" static front)
  int polarity = 0;                        // +1: vy anomaly above its running level, −1: below (shown as + / −)
  double birth_time_s = 0;                 // time of the first point of the fit
  double birth_height_m = 0;               // fitted height at birth_time_s
  double speed_m_per_s = 0;                // fitted speed (dh/dt), signed
  double speed_err_m_per_s = kNaN;         // standard error of the speed (NaN = unknown)
  double last_time_s = 0;                  // time of the last point the front was seen
  double current_height_m = kNaN;          // height now (NaN if the front is dead)
  bool live = false;                       // still being tracked

  // The fitted line at time t: h(t) = birth_height_m + speed_m_per_s (t − birth_time_s).
  double height_at(double t_s) const { return birth_height_m + speed_m_per_s * (t_s - birth_time_s); }
};

// Scene parameters and global wave measurements printed on the frame.
struct FrameLabels {
  double gravity_g = kNaN;                 // G, in multiples of g
  double youngs_modulus_pa = kNaN;         // E, Pa
  double outlet_width_m = kNaN;            // D, m
  double gamma = kNaN;                     // Γ (dimensionless, see PHYSICS.md)
  double speed_m_per_s = kNaN;             // current global front speed (NaN = unresolved)
  double speed_err_m_per_s = kNaN;         // its error
  double frequency_hz = kNaN;              // front frequency (NaN = unresolved)
  double frequency_err_hz = kNaN;          // its error
  double static_speed_m_per_s = kNaN;      // the opening front's speed from first arrivals (NaN = unresolved)
  double static_speed_err_m_per_s = kNaN;  // its error
  int fronts_not_drawn = 0;                // finished flow fronts off the measured speed, not drawn (app/render_output.cpp)
  std::string title;                       // optional free text (scene name), shown top left
};

// The spacetime field: mean vertical velocity binned in height, one row per sample time.
struct SpacetimeField {
  std::vector<double> times_s;             // sample times, increasing (rows)
  std::vector<double> heights_m;           // bin centres, increasing and uniform (columns)
  std::vector<double> vy_m_per_s;          // [times_s.size() x heights_m.size()], row-major; NaN = no data
  double vmin_m_per_s = kNaN;              // colour range; NaN = symmetric ±max|v| of the field
  double vmax_m_per_s = kNaN;
  double t_axis_max_s = kNaN;              // right end of the time axis (NaN = max(current time, last sample))
  double t_axis_min_s = kNaN;              // left end (NaN = first sample, or 0)
  double h_axis_max_m = kNaN;              // top of the height axis (NaN = the top bin's edge), e.g. the column's top
  std::string quantity = "mean v_y";       // what the field holds (the legend and the title say it, in m/s)
};

// What one frame shows.
struct FrameInput {
  double time_s = 0;                       // simulated time of the frame (cursor position)
  // Silo geometry (outlet centred at width_m / 2 on the floor y = 0).
  double width_m = 63.1;
  double height_m = 700.0;
  double outlet_width_m = 15.0;
  double fill_height_m = kNaN;             // top of the granular column (NaN = computed from max(y + r))
  // The walls as drawn, segments (x0, y0, x1, y1) in m, from the scene's wall list (sim/walls/); empty =
  // the flat silo drawn from width_m, height_m and outlet_width_m (a frame from a foreign file).
  std::vector<std::array<double, 4>> wall_segments_m;
  // Particles (same length each), positions and radius in m, vertical velocity in m/s.
  std::vector<double> x_m, y_m, vy_m_per_s, radius_m;
  double vy_min_m_per_s = -2.0;            // colour range of the discs
  double vy_max_m_per_s = 2.0;
  std::optional<WindowM> zoom;             // view window on the silo; unset = the filled column
  SpacetimeField spacetime;                // the live spacetime panel (empty = panel shows "no data yet")
  std::vector<FrontMark> fronts;           // tracked fronts
  FrameLabels labels;                      // text block

  // Copies the particle columns of a snapshot (x, y, vy, radius) and its time.
  void set_particles(const sim::Snapshot& snap);
  // Sets the silo geometry, the G, E, D labels, the disc colour range (default_vy_range_m_per_s) and,
  // if the particles have no radii yet, the scene's radius for every particle.
  void set_scene(const sim::SimConfig& cfg);
  // Number of particles.
  std::size_t size() const { return x_m.size(); }
};

// Disc colour range ±v for a scene: 2 m/s for the paper's default silo (G = 1, D = 15 m, W = 63.1 m),
// scaled like the Beverloo column speed, v ∝ sqrt(G) D^1.5 / W, and rounded up to 1, 2 or 5 × 10^k.
double default_vy_range_m_per_s(const sim::SimConfig& cfg);

// Builds a FrameInput from a snapshot and a scene (convenience for the app).
FrameInput make_frame_input(const sim::Snapshot& snap, const sim::SimConfig& cfg);

}  // namespace silo::render
