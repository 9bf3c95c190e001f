// The VTK files as a sink of a run (docs/outputs.md): each drawn frame becomes vtk/frame_NNNNNN.vtp
// (NNNNNN = the frame's index in run.h5's /frames) and an entry of frames.pvd, the ParaView time
// series; the end of the run writes spacetime.vti (every sample up to 4096 of them; a longer record is
// thinned uniformly by averaging pairs of columns, so the memory plateaus: the full field is run.h5's). It runs where every sink runs, on the consumer
// thread (app/run/consumer_thread.h), never on the simulation thread.
//
// Each .vtp is written under a temporary name and renamed at once (a frame file is whole or absent);
// frames.pvd.partial is rewritten after every frame (a killed run leaves a collection of the frames it
// wrote) and, like spacetime.vti, takes its final name with the run's other files (OutputDir).
#pragma once
#include <string>
#include <vector>

#include "analysis/baseline.h"
#include "app/output_dir.h"
#include "app/run_consumer.h"
#include "app/thinned_record.h"
#include "app/vtk_files.h"

namespace silo::app {

class VtkOutput : public FrameSink {
 public:
  // first_frame_index: the index of the next frame (a resumed run's count of stored frames); earlier:
  // the collection's entries so far (a resumed run's frames whose .vtp exists).
  VtkOutput(OutputDir& out, std::vector<double> heights_m, int first_frame_index = 0, std::vector<PvdEntry> earlier = {});
  void consume(const Frame& f, const WaveTrackers& trackers) override;
  void finish(const analysis::RunWaves& report) override;
  void replay(const Frame& f) override { add_columns(f); }
  std::int64_t frames_written() const { return frames_written_; }
  // Median wall time to write one .vtp (and rewrite frames.pvd), s; 0 before the first.
  double frame_write_median_s() const;

 private:
  void add_columns(const Frame& f);
  std::string dir_, pvd_partial_, vti_partial_;
  int next_index_;
  std::vector<PvdEntry> entries_;
  std::vector<double> heights_m_;
  // vy, φ and the anomaly (NaN until the baseline's delay has passed) of every sample, thinned to 4096
  // columns past that (app/thinned_record.h): the record spacetime.vti is written from.
  ThinnedRecord record_;
  std::size_t samples_ = 0;
  bool every_sample_has_phi_ = true;  // φ is in the image only if every sample had it
  analysis::CentredBaseline baseline_;
  std::size_t next_anomaly_row_ = 0;
  std::int64_t frames_written_ = 0;
  std::vector<double> write_s_;
};

// The frames of DIR/vtk/ a run keeps, as collection entries: frames 0 … count − 1 (a resumed run's frames
// before its checkpoint, at their stored times) whose .vtp is there. Every other vtk/frame_*.vtp is removed:
// those a resumed run writes again, and all of an earlier run's for a new run into a used folder
// (frame_times_s empty), which would otherwise stay beside the new frames.
std::vector<PvdEntry> keep_vtk_frames(const std::string& dir, const std::vector<double>& frame_times_s);

}  // namespace silo::app
