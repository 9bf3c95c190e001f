// The scene protocol: settle with the plug in (temporary drag) until the kinetic energy per
// particle is below the threshold, then open the outlet at once and drain. The clock is reset
// at the opening, so the drain of a cached settled packing and of a fresh one are identical.
// A settle still above the threshold at protocol.settle_max_time_s goes on for up to
// protocol.settle_extension times as long with a quarter of the drag (docs/engine.md, "Settling":
// the full drag overdamps a soft, tall column and caps a fall at G g / c); converged = false only
// if that too ends above the threshold.
#pragma once
#include <functional>

#include "sim/engine.h"

namespace silo::sim {

struct SettleResult {
  double settle_time_s = 0;        // simulated settling time
  std::int64_t settle_steps = 0;
  double ke_per_particle_j = 0;    // at the end
  bool converged = false;          // reached the threshold (in stage 1 or in the extension)
  bool extended = false;           // stage 1 ended at settle_max_time_s; the low-drag extension ran
};

// The extension's drag, as a fraction of protocol.settle_damping_per_s.
constexpr double kLateSettleDampingFactor = 0.25;
double late_settle_damping_per_s(const SimConfig& cfg);

// Progress callback: (simulated settle time, kinetic energy per particle).
using SettleProgress = std::function<void(double, double)>;

SettleResult settle(Engine& engine, const SettleProgress& progress = {});

// Remove the plug and restart the clock at zero.
void open_and_reset(Engine& engine);

}  // namespace silo::sim
