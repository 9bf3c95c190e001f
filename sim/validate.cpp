#include "sim/validate.h"

#include <cmath>
#include <sstream>

#include "sim/engine.h"
#include "sim/init_particles.h"

namespace silo::sim {
namespace {

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string join(const std::vector<ConfigIssue>& issues) {
  std::string out;
  for (const auto& i : issues) {
    if (!out.empty()) out += "\n";
    out += i.key + " = " + i.value + ": " + i.message;
  }
  return out;
}

}  // namespace

ConfigError::ConfigError(std::vector<ConfigIssue> issues)
    : std::invalid_argument(join(issues)), issues_(std::move(issues)) {}

int max_particles_that_fit(const SimConfig& cfg) { return lattice_capacity(cfg, 1.02 * cfg.diameter_m, cfg.height_m); }

std::vector<ConfigIssue> validate(const SimConfig& c) {
  std::vector<ConfigIssue> out;
  auto range = [&](const char* key, double v, double lo, double hi, bool lo_open, const char* what) {
    const bool bad = !std::isfinite(v) || (lo_open ? v <= lo : v < lo) || v > hi;
    if (bad) out.push_back({key, fmt(v), what});
  };
  range("particles.count", c.count, 1, 1e8, false, "must be an integer from 1 to 1e8");
  range("particles.diameter_m", c.diameter_m, 0, 1e3, true, "must be > 0 m");
  range("particles.density_kg_per_m3", c.density_kg_per_m3, 0, 1e6, true, "must be > 0 kg/m^3");
  range("particles.youngs_modulus_pa", c.youngs_modulus_pa, 0, 1e12, true, "must be > 0 Pa (the paper uses 1e4 to 1e7)");
  range("particles.poisson_ratio", c.poisson_ratio, -1, 0.5, true, "must be in (-1, 0.5)");
  if (c.poisson_ratio == 0.5) out.push_back({"particles.poisson_ratio", "0.5", "must be in (-1, 0.5)"});
  range("particles.restitution", c.restitution, 0, 1, true, "must be in (0, 1]");
  range("particles.friction", c.friction, 0, 10, false, "must be >= 0");
  // One lattice column needs d plus its ±0.01 d jitter (widths of 1 to 1.02 d passed, then "at most 0 fit").
  range("silo.width_m", c.width_m, 1.02 * c.diameter_m, 1e6, false, "must be at least 1.02 particle diameters (one column of spheres with its jitter)");
  range("silo.height_m", c.height_m, c.diameter_m, 1e7, false, "must be at least one particle diameter");
  if (c.dimension == Dimension::Quasi2D)
    range("silo.depth_m", c.depth_m, c.diameter_m, 1e6, false, "must be at least one particle diameter (1.1 d in the paper)");
  if (c.outlet_width_m <= 0 || c.outlet_width_m >= c.width_m || !std::isfinite(c.outlet_width_m))
    out.push_back({"silo.outlet_width_m", fmt(c.outlet_width_m),
                   "must be > 0 and narrower than the silo (silo.width_m = " + fmt(c.width_m) + " m)"});
  range("silo.hopper_half_angle_deg", c.hopper_half_angle_deg, 0, 80, false, "must be in [0, 80] degrees from the vertical (0 = a flat floor)");
  if (c.hopper_half_angle_deg > 0 && std::isfinite(c.width_m) && c.outlet_width_m < c.width_m) {
    const double h = 0.5 * (c.width_m - c.outlet_width_m) / std::tan(c.hopper_half_angle_deg * M_PI / 180.0);
    if (!(h < 0.5 * c.height_m))
      out.push_back({"silo.hopper_half_angle_deg", fmt(c.hopper_half_angle_deg),
                     "makes a wedge " + fmt(h) + " m high: more than half the silo's height (silo.height_m = " + fmt(c.height_m) + " m)"});
  }
  range("gravity.g", c.gravity_g, 0, 1e3, false, "must be >= 0 (in multiples of g = 9.8 m/s^2; the paper uses 0.1 to 20)");
  range("neighbours.skin_m", c.skin_m, 0, 10 * c.diameter_m, true, "must be > 0 and at most 10 diameters");
  range("protocol.settle_max_time_s", c.settle_max_time_s, 0, 1e6, false, "must be >= 0 s");
  range("protocol.settle_extension", c.settle_extension, 0, 100, false, "must be in [0, 100] (in units of protocol.settle_max_time_s; 0 = stop at the cap)");
  range("protocol.drain_time_s", c.drain_time_s, 0, 1e6, false, "must be >= 0 s");
  range("protocol.settle_ke_j", c.settle_ke_per_particle_j, 0, 1e12, true, "must be > 0 J");
  range("time.dt_contact_fraction", c.dt_contact_fraction, 0, 0.2, true, "must be in (0, 0.2] (0.02 = 50 steps per collision)");
  range("run.threads", c.threads, 0, 1024, false, "must be 0 (all cores) or a positive count");
  if (out.empty()) {
    const double limit = Engine::max_stable_dt_s(c);
    if (!(c.dt_s > 0) || c.dt_s > limit)
      out.push_back({"time.dt_s", fmt(c.dt_s),
                     "must be > 0 and at most the stability limit " + fmt(limit) +
                         " s for E = " + fmt(c.youngs_modulus_pa) + " Pa (0.2 of the Rayleigh time " +
                         fmt(Engine::rayleigh_time_s(c)) + " s)"});
    const int fit = max_particles_that_fit(c);
    if (c.count > fit)
      out.push_back({"particles.count", std::to_string(c.count),
                     "more particles than fit: at most " + std::to_string(fit) + " fit in a " + fmt(c.width_m) + " x " +
                         fmt(c.height_m) + " m silo"});
  }
  return out;
}

void throw_if_invalid(const SimConfig& cfg) {
  auto issues = validate(cfg);
  if (!issues.empty()) throw ConfigError(std::move(issues));
}

}  // namespace silo::sim
