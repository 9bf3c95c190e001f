#include "sim/protocol.h"

namespace silo::sim {

SettleResult settle(Engine& engine, const SettleProgress& progress) {
  const SimConfig& cfg = engine.config();
  const int chunk = std::max(1, static_cast<int>(0.01 / cfg.dt_s));  // check every 0.01 s
  const std::int64_t max_steps = static_cast<std::int64_t>(cfg.settle_max_time_s / cfg.dt_s);
  SettleResult r;
  engine.set_settle_damping(cfg.settle_damping_per_s);
  while (r.settle_steps < max_steps) {
    engine.step(chunk);
    r.settle_steps += chunk;
    r.ke_per_particle_j = engine.kinetic_energy_j() / static_cast<double>(engine.particle_count());
    if (progress) progress(r.settle_steps * cfg.dt_s, r.ke_per_particle_j);
    if (r.ke_per_particle_j < cfg.settle_ke_per_particle_j) {
      r.converged = true;
      break;
    }
  }
  engine.set_settle_damping(0.0);
  r.settle_time_s = r.settle_steps * cfg.dt_s;
  return r;
}

void open_and_reset(Engine& engine) {
  engine.open_outlet();
  engine.reset_clock();
}

}  // namespace silo::sim
