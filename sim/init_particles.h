// Creating the particles of a scene: the paper's random positions and velocities (random
// sequential addition without overlaps), or a faster jittered hexagonal lattice in the
// mid-plane, which settles in a fraction of the time.
#pragma once
#include <string>

#include "sim/config.h"
#include "sim/particles.h"
#include "sim/rng.h"
#include "sim/walls/wall_list.h"

namespace silo::sim {

// Fills `p` with cfg.count particles inside the silo, tags 0..count-1: no centre nearer than R to a
// wall of `walls` (a hopper's wedge stays empty). Throws std::runtime_error when they cannot be placed
// (say how many fitted).
void create_particles(const SimConfig& cfg, const WallList& walls, SplitMix64& rng, Particles& p);

// Rows of a hexagonal lattice of spacing s in width W: particles per row and row pitch.
int lattice_capacity(const SimConfig& cfg, double spacing, double height);

}  // namespace silo::sim
