// The HDF5 store as a sink of a run: run.h5 gets the scene, every spacetime column, the exits,
// the drawn frames, periodic checkpoints and, at the end, the waves. It is flushed every
// output.flush_interval_s of wall time and at each checkpoint, so a killed run loses at most
// that much and stays readable.
#pragma once
#include <chrono>
#include <memory>

#include "app/output_dir.h"
#include "app/run_consumer.h"
#include "app/store/store_writer.h"

namespace silo::app {

std::vector<store::Attribute> scene_attributes(const Scene& scene);
Scene scene_from_attributes(const std::vector<store::Attribute>& attributes, const std::string& source);

class StoreOutput : public FrameSink {
 public:
  // A new run.h5 (written as run.h5.partial until the run ends).
  StoreOutput(const Scene& scene, OutputDir& out, std::vector<double> heights_m);
  // Continue `path` from its checkpoint (--resume).
  StoreOutput(const Scene& scene, const std::string& path, std::vector<double> heights_m);
  void consume(const Frame& f, const WaveTrackers& trackers) override;
  void finish(const analysis::RunWaves& report) override;

 private:
  const Scene& scene_;
  std::unique_ptr<store::StoreWriter> writer_;
  std::vector<double> heights_;
  std::chrono::steady_clock::time_point last_flush_;
};

}  // namespace silo::app
