// A settled packing as a LAMMPS data file (atom_style sphere), for the side-by-side benchmark
// in bench/: the same particles, velocities and spins run in both engines.
#pragma once
#include <string>

#include "sim/engine.h"

namespace silo::app {

// The silo as a LAMMPS box, m: x [0, W], y [-2 d, H] (room below the floor for the spheres falling out
// of the outlet until they are removed), z [0, depth]. Written by the data file and by frames.dump.
struct LammpsBox {
  double xlo, xhi, ylo, yhi, zlo, zhi;
};
LammpsBox lammps_box(const sim::SimConfig& c);

// Box: lammps_box. Atoms: id type diameter density x y z;
// Velocities: id vx vy vz wx wy wz. Ids are tags + 1.
void write_lammps_data(const std::string& path, const sim::Engine& engine);

}  // namespace silo::app
