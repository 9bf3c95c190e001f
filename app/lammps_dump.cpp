#include "app/lammps_dump.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace silo::app {

void write_lammps_dump_frame(std::FILE* f, const sim::Snapshot& s, double time_s, const LammpsBox& b) {
  std::fprintf(f, "ITEM: TIME\n%.17g\nITEM: TIMESTEP\n%lld\nITEM: NUMBER OF ATOMS\n%zu\n", time_s,
               static_cast<long long>(s.step), s.tag.size());
  std::fprintf(f, "ITEM: BOX BOUNDS ff ff ff\n%.17g %.17g\n%.17g %.17g\n%.17g %.17g\n", b.xlo, b.xhi, b.ylo, b.yhi, b.zlo, b.zhi);
  std::fprintf(f, "ITEM: ATOMS id type x y z vx vy vz radius\n");
  for (std::size_t k = 0; k < s.tag.size(); ++k)
    std::fprintf(f, "%d 1 %.9g %.9g %.9g %.9g %.9g %.9g %.9g\n", s.tag[k] + 1, s.x[k], s.y[k], s.z[k], s.vx[k], s.vy[k], s.vz[k],
                 s.radius[k]);
}

namespace {
// The text of the first n frames of a dump (each starts at a line "ITEM: TIME").
std::string first_frames(const std::string& path, int n) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const std::string mark = "ITEM: TIME\n";
  std::size_t at = 0;
  for (int k = 0; k <= n; ++k) {
    at = text.find(mark, k == 0 ? 0 : at + 1);
    if (at == std::string::npos) return text;
  }
  return text.substr(0, at);
}
}  // namespace

LammpsDumpOutput::LammpsDumpOutput(const Scene& scene, OutputDir& out, int keep_frames)
    : box_(lammps_box(scene.sim)), path_(out.temp_path("frames.dump")) {
  // A run that ended left frames.dump; a killed one, frames.dump.partial (path_ itself, read before it is rewritten).
  std::string earlier;
  if (keep_frames >= 0) {
    const std::string done = out.final_path("frames.dump");
    earlier = first_frames(std::ifstream(done).good() ? done : path_, keep_frames);
  }
  file_ = std::fopen(path_.c_str(), "w");
  if (!file_) throw std::runtime_error(path_ + ": cannot write the LAMMPS dump");
  if (!earlier.empty()) std::fwrite(earlier.data(), 1, earlier.size(), file_);
}

LammpsDumpOutput::~LammpsDumpOutput() {
  if (file_) std::fclose(file_);
}

void LammpsDumpOutput::consume(const Frame& f, const WaveTrackers&) {
  if (!f.draw || !f.snapshot) return;
  write_lammps_dump_frame(file_, *f.snapshot, f.time_s, box_);
  if (std::fflush(file_) != 0) throw std::runtime_error(path_ + ": writing the LAMMPS dump failed");
}

void LammpsDumpOutput::finish(const analysis::RunWaves&) {
  const bool ok = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!ok) throw std::runtime_error(path_ + ": writing the LAMMPS dump failed");
}

}  // namespace silo::app
