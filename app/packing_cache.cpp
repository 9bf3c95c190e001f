#include "app/packing_cache.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "sim/checkpoint_io.h"

namespace silo::app {

std::string cache_directory() {
  if (const char* d = std::getenv("SILO_CACHE_DIR"); d && *d) return d;
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return std::string(x) + "/silo";
  if (const char* h = std::getenv("HOME"); h && *h) return std::string(h) + "/.cache/silo";
  return "/tmp/silo-cache";
}

std::string settle_key(const sim::SimConfig& c) {
  std::ostringstream s;
  s.precision(17);
  // Version tag first: bump it when the engine's settling changes.
  s << "v2|" << c.count << '|' << c.diameter_m << '|' << c.density_kg_per_m3 << '|' << c.youngs_modulus_pa << '|'
    << c.poisson_ratio << '|' << c.restitution << '|' << c.friction << '|' << c.width_m << '|' << c.height_m << '|'
    << c.depth_m << '|' << c.gravity_g << '|' << c.dt_s << '|' << static_cast<int>(c.init) << '|' << c.seed << '|'
    << c.init_speed_m_per_s << '|' << c.settle_ke_per_particle_j << '|' << c.settle_max_time_s << '|'
    << c.settle_damping_per_s << '|' << static_cast<int>(c.dimension) << '|' << static_cast<int>(c.precision);
  // FNV-1a 64 of the description.
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char ch : s.str()) h = (h ^ ch) * 1099511628211ULL;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

Prepared prepare_settled(const sim::SimConfig& cfg, Progress& progress, bool use_cache, bool open) {
  Prepared out;
  const std::string dir = cache_directory();
  out.cache_file = dir + "/settled-" + settle_key(cfg) + ".bin";
  sim::Checkpoint cp;
  if (use_cache && sim::read_checkpoint_binary(out.cache_file, cp)) {
    out.engine = std::make_unique<sim::Engine>(cfg, cp);
    out.from_cache = true;
    out.settle.converged = true;
    out.settle.settle_time_s = cp.time_s;
    out.settle.settle_steps = cp.step;
    out.settle.ke_per_particle_j = out.engine->kinetic_energy_j() / static_cast<double>(out.engine->particle_count());
  } else {
    const auto t0 = std::chrono::steady_clock::now();
    out.engine = std::make_unique<sim::Engine>(cfg);
    auto last = t0;
    std::int64_t last_steps = 0;
    out.settle = sim::settle(*out.engine, [&](double t, double ke) {
      const auto now = std::chrono::steady_clock::now();
      const double dt = std::chrono::duration<double>(now - last).count();
      const std::int64_t steps = out.engine->step_count();
      if (dt > 0.5) {
        char extra[96];
        std::snprintf(extra, sizeof extra, "KE %.2e J/particle (target %.1e)", ke, cfg.settle_ke_per_particle_j);
        progress.update("settle", t, cfg.settle_max_time_s, (steps - last_steps) / dt, extra);
        last = now;
        last_steps = steps;
      }
    });
    progress.finish();
    out.settle_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (use_cache) {
      std::error_code ec;
      std::filesystem::create_directories(dir, ec);
      try {
        sim::write_checkpoint_binary(out.cache_file, out.engine->checkpoint());
      } catch (const std::exception& e) {
        progress.message(std::string("note: could not cache the settled packing: ") + e.what());
      }
    }
  }
  if (open) sim::open_and_reset(*out.engine);
  return out;
}

}  // namespace silo::app
