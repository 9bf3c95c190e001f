// The HDF5 store as a sink of a run: run.h5 gets the scene, every spacetime column, the exits,
// the drawn frames, periodic checkpoints and, at the end, the waves. It is flushed every
// output.flush_interval_s of wall time and at each checkpoint, so a killed run loses at most
// that much and stays readable.
#pragma once
#include <chrono>
#include <memory>

#include "app/output_dir.h"
#include "app/run_consumer.h"
#include "app/store/store_reader.h"
#include "app/store/store_writer.h"

namespace silo::app {

// Every scene key as a /scene attribute: reals float64, integers and booleans int64, text and choices
// as their plain text ("default"), lists as 1-D float64 arrays.
std::vector<store::Attribute> scene_attributes(const Scene& scene);
// How /scene stores text: Plain (silo-run-2 and foreign files) or QuotedToml (silo-run-1: '"default"',
// lists as '[0.1, 0.2]').
enum class SceneText { Plain, QuotedToml };
// The scene of those attributes (keys of other versions are ignored; missing ones keep the defaults).
Scene scene_from_attributes(const std::vector<store::Attribute>& attributes, const std::string& source,
                            SceneText text = SceneText::Plain);
// The scene of a run file's /scene, in whichever way that file stores text (silo analyze, render, --resume).
Scene scene_from_store(const store::StoreReader& reader, const std::string& source);

class StoreOutput : public FrameSink {
 public:
  // A new run.h5 (written as run.h5.partial until the run ends).
  StoreOutput(const Scene& scene, OutputDir& out, std::vector<double> heights_m);
  // Continue `path` from its checkpoint (--resume), once store::cut_back_to_checkpoint(path) has run.
  // The file is reopened for writing at the first frame, so that the stored record can be read back
  // for the replay until then (HDF5 does not open a file for reading that the process writes).
  StoreOutput(const Scene& scene, const std::string& path, std::vector<double> heights_m);
  void consume(const Frame& f, const WaveTrackers& trackers) override;
  void finish(const analysis::RunWaves& report) override;

 private:
  store::StoreWriter& writer();
  const Scene& scene_;
  std::string resume_path_;  // reopened by writer() at the first use
  std::unique_ptr<store::StoreWriter> writer_;
  std::vector<double> heights_;
  std::chrono::steady_clock::time_point last_flush_;
};

}  // namespace silo::app
