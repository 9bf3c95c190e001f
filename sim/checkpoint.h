// Checkpoint: the full engine state, enough to continue a run bit for bit.
// Plain vectors, in tag order, so that the store (app/) can write it without knowing the engine.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace silo::sim {

struct Checkpoint {
  std::int64_t step = 0;
  double time_s = 0.0;
  bool outlet_open = false;
  std::uint64_t rng_state = 0;   // state of the engine's random generator
  // Per particle still in the silo, sorted by tag.
  std::vector<std::int32_t> tag;
  std::vector<double> radius;
  std::vector<double> x, y, z, vx, vy, vz, wx, wy, wz;       // position m, velocity m/s, angular velocity rad/s
  std::vector<double> fx, fy, fz, tx, ty, tz;                // force N and torque N m of the last step (Verlet needs them)
  // Wall contact histories: a slot per wall, 3 components each, row-major [particle][slot][xyz], the
  // slots named by wall_ids (sim/walls/wall_list.h; empty: the flat silo's five, as written before).
  std::vector<double> wall_history;
  std::vector<std::string> wall_ids;
  // Particle-particle contact histories, one row per touching pair (tag_a < tag_b), history as seen from a.
  std::vector<std::int32_t> pair_tag_a, pair_tag_b;
  std::vector<double> pair_history;                          // [pair][xyz]
  // Particles that left through the outlet: tag and exit time.
  std::vector<std::int32_t> exit_tag;
  std::vector<double> exit_time_s;

  int wall_slots() const { return wall_ids.empty() ? 5 : static_cast<int>(wall_ids.size()); }
};

}  // namespace silo::sim
