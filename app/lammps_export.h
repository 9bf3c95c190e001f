// A settled packing as a LAMMPS data file (atom_style sphere), for the side-by-side benchmark
// in bench/: the same particles, velocities and spins run in both engines.
#pragma once
#include <string>

#include "sim/engine.h"

namespace silo::app {

// Box: x [0, W], y [-2 d, H], z [0, depth]. Atoms: id type diameter density x y z;
// Velocities: id vx vy vz wx wy wz. Ids are tags + 1.
void write_lammps_data(const std::string& path, const sim::Engine& engine);

}  // namespace silo::app
