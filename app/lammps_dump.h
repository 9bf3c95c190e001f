// frames.dump: the drawn frames as a LAMMPS text dump (the `dump custom` layout), which OVITO opens as
// a trajectory (docs/outputs.md). On request only (output.lammps_dump). Per frame:
//   ITEM: TIME (simulated time since the opening, s) / ITEM: TIMESTEP (the step) /
//   ITEM: NUMBER OF ATOMS / ITEM: BOX BOUNDS ff ff ff (lammps_box, m) /
//   ITEM: ATOMS id type x y z vx vy vz radius   (id = tag + 1, type 1; SI units, as `units si`)
// The silo has walls on every side, so no bound is periodic (pp would make OVITO wrap neighbours
// across the side walls). Written as frames.dump.partial, flushed after every frame, renamed at the end.
#pragma once
#include <cstdio>
#include <string>

#include "app/output_dir.h"
#include "app/run_consumer.h"
#include "app/lammps_export.h"
#include "sim/snapshot.h"

namespace silo::app {

// One frame of the dump (its header and one line per sphere).
void write_lammps_dump_frame(std::FILE* f, const sim::Snapshot& s, double time_s, const LammpsBox& box);

class LammpsDumpOutput : public FrameSink {
 public:
  // keep_frames >= 0 (a resumed run): the first keep_frames frames of the folder's frames.dump (those
  // before the checkpoint) are kept and the new frames follow them.
  LammpsDumpOutput(const Scene& scene, OutputDir& out, int keep_frames = -1);
  ~LammpsDumpOutput() override;
  void consume(const Frame& f, const WaveTrackers& trackers) override;
  void finish(const analysis::RunWaves& report) override;

 private:
  LammpsBox box_;
  std::string path_;
  std::FILE* file_ = nullptr;
};

}  // namespace silo::app
