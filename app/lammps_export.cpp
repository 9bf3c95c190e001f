#include "app/lammps_export.h"

#include <cstdio>
#include <stdexcept>

namespace silo::app {

LammpsBox lammps_box(const sim::SimConfig& c) { return {0.0, c.width_m, -2.0 * c.diameter_m, c.height_m, 0.0, c.depth_m}; }

void write_lammps_data(const std::string& path, const sim::Engine& engine) {
  const sim::SimConfig& c = engine.config();
  const sim::Checkpoint s = engine.checkpoint();  // tag order, with spins
  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "w");
  if (!f) throw std::runtime_error(path + ": cannot write the LAMMPS data file");
  std::fprintf(f, "LAMMPS data file written by silo (settled packing, plug removed)\n\n");
  std::fprintf(f, "%zu atoms\n1 atom types\n\n", s.tag.size());
  const LammpsBox b = lammps_box(c);
  std::fprintf(f, "%.17g %.17g xlo xhi\n%.17g %.17g ylo yhi\n%.17g %.17g zlo zhi\n\n", b.xlo, b.xhi, b.ylo, b.yhi, b.zlo, b.zhi);
  std::fprintf(f, "Atoms # sphere\n\n");
  for (std::size_t k = 0; k < s.tag.size(); ++k)
    std::fprintf(f, "%d 1 %.17g %.17g %.17g %.17g %.17g\n", s.tag[k] + 1, 2.0 * s.radius[k], c.density_kg_per_m3, s.x[k],
                 s.y[k], s.z[k]);
  std::fprintf(f, "\nVelocities\n\n");
  for (std::size_t k = 0; k < s.tag.size(); ++k)
    std::fprintf(f, "%d %.17g %.17g %.17g %.17g %.17g %.17g\n", s.tag[k] + 1, s.vx[k], s.vy[k], s.vz[k], s.wx[k], s.wy[k],
                 s.wz[k]);
  const bool ok = std::fclose(f) == 0;
  if (!ok || std::rename(tmp.c_str(), path.c_str()) != 0) throw std::runtime_error(path + ": writing the LAMMPS data file failed");
}

}  // namespace silo::app
