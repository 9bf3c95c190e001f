// Checkpoint: the full engine state, enough to continue a run bit for bit.
// Plain vectors, in tag order, so that the store (app/) can write it without knowing the engine.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "sim/particles.h"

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

// The one list of a checkpoint's per-particle real fields, in file order (issue 12): the engine that
// writes and reads them (with the Particles array each one is, particles.h), the cache file
// (checkpoint_io.cpp), the checks (checkpoint_check.cpp) and run.h5's store (app/store) all walk it.
struct CheckpointParticleField {
  const char* name;                          // the dataset's name in run.h5's /checkpoint
  std::vector<double> Checkpoint::*member;
  std::vector<double> Particles::*particles;  // the engine's array it is
};
#define SILO_CHECKPOINT_FIELD(f) {#f, &Checkpoint::f, &Particles::f}
inline constexpr CheckpointParticleField kCheckpointParticleFields[] = {
    SILO_CHECKPOINT_FIELD(radius), SILO_CHECKPOINT_FIELD(x),  SILO_CHECKPOINT_FIELD(y),  SILO_CHECKPOINT_FIELD(z),
    SILO_CHECKPOINT_FIELD(vx),     SILO_CHECKPOINT_FIELD(vy), SILO_CHECKPOINT_FIELD(vz), SILO_CHECKPOINT_FIELD(wx),
    SILO_CHECKPOINT_FIELD(wy),     SILO_CHECKPOINT_FIELD(wz), SILO_CHECKPOINT_FIELD(fx), SILO_CHECKPOINT_FIELD(fy),
    SILO_CHECKPOINT_FIELD(fz),     SILO_CHECKPOINT_FIELD(tx), SILO_CHECKPOINT_FIELD(ty), SILO_CHECKPOINT_FIELD(tz)};
#undef SILO_CHECKPOINT_FIELD

}  // namespace silo::sim
