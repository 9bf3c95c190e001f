#include "sim/protocol.h"

namespace silo::sim {

namespace {

// Settles with drag `damping` for at most `max_steps` more steps, checking every `chunk` steps.
// Returns true when the KE per particle fell below the target.
bool settle_stage(Engine& engine, double damping, std::int64_t max_steps, int chunk, std::int64_t& steps_done,
                  SettleResult& r, const SettleProgress& progress) {
  const SimConfig& cfg = engine.config();
  engine.set_settle_damping(damping);
  std::int64_t steps = 0;
  while (steps < max_steps) {
    engine.step(chunk);
    steps += chunk;
    steps_done += chunk;
    r.ke_per_particle_j = engine.kinetic_energy_j() / static_cast<double>(engine.particle_count());
    if (progress) progress(steps_done * cfg.dt_s, r.ke_per_particle_j);
    if (r.ke_per_particle_j < cfg.settle_ke_per_particle_j) return true;
  }
  return false;
}

}  // namespace

double late_settle_damping_per_s(const SimConfig& cfg) { return kLateSettleDampingFactor * cfg.settle_damping_per_s; }

SettleResult settle(Engine& engine, const SettleProgress& progress) {
  const SimConfig& cfg = engine.config();
  const int chunk = std::max(1, static_cast<int>(0.01 / cfg.dt_s));  // check every 0.01 s
  const std::int64_t max_steps = static_cast<std::int64_t>(cfg.settle_max_time_s / cfg.dt_s);
  SettleResult r;
  // Stage 1: the drag protocol.settle_damping_per_s up to protocol.settle_max_time_s (unchanged: a
  // scene that converges here settles to the same bits as before the extension existed).
  r.converged = settle_stage(engine, cfg.settle_damping_per_s, max_steps, chunk, r.settle_steps, r, progress);
  // Stage 2: still moving at the cap. The strong drag overdamps what is left (a soft column that
  // creeps down at the drag-limited speed G g / c, grains that fall at it): go on with a quarter of
  // the drag, near critical for the slowest mode of a tall soft column, for up to protocol.settle_extension times as long.
  const std::int64_t extension_steps = static_cast<std::int64_t>(cfg.settle_extension * cfg.settle_max_time_s / cfg.dt_s);
  if (!r.converged && extension_steps > 0 && cfg.settle_damping_per_s > 0) {
    r.extended = true;
    r.converged = settle_stage(engine, late_settle_damping_per_s(cfg), extension_steps, chunk, r.settle_steps, r, progress);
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
