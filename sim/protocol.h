// The scene protocol: settle with the plug in (temporary drag) until the kinetic energy per
// particle is below the threshold, then open the outlet at once and drain. The clock is reset
// at the opening, so the drain of a cached settled packing and of a fresh one are identical.
#pragma once
#include <functional>

#include "sim/engine.h"

namespace silo::sim {

struct SettleResult {
  double settle_time_s = 0;        // simulated settling time
  std::int64_t settle_steps = 0;
  double ke_per_particle_j = 0;    // at the end
  bool converged = false;          // reached the threshold before settle_max_time_s
};

// Progress callback: (simulated settle time, kinetic energy per particle).
using SettleProgress = std::function<void(double, double)>;

SettleResult settle(Engine& engine, const SettleProgress& progress = {});

// Remove the plug and restart the clock at zero.
void open_and_reset(Engine& engine);

}  // namespace silo::sim
