// RunConsumer: everything that happens to a Frame after the simulation thread publishes it:
// the two wave trackers (the flow waves and the static front, analysis/run_wave_config.h) take the
// new spacetime columns, the store appends them with the exits and the frame, the renderer draws the
// frame to PNG / MP4. It runs on the consumer thread (or inline); it never touches the engine.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "analysis/wave_tracker.h"
#include "app/frame.h"
#include "app/scene.h"

namespace silo::app {

// The run's two wave trackers, as the sinks see them.
struct WaveTrackers {
  const analysis::WaveTracker& flow;          // the paper's waves, in the flowing column
  const analysis::WaveTracker& static_front;  // the opening front and the static-packing traces
  analysis::RunWaves report() const { return {flow.report(), static_front.report()}; }
};

class FrameSink {  // a store or a renderer
 public:
  virtual ~FrameSink() = default;
  virtual void consume(const Frame& f, const WaveTrackers& trackers) = 0;
  virtual void finish(const analysis::RunWaves& report) = 0;   // close valid files
  virtual void replay(const Frame&) {}   // data from before a --resume (already stored): update history only
};

class RunConsumer {
 public:
  // opening_time_s: when the outlet was opened on the frames' clock (0 for silo run; the GUI's later).
  RunConsumer(const Scene& scene, std::vector<double> heights_m, double opening_time_s = 0);
  void add_sink(std::unique_ptr<FrameSink> sink) { sinks_.push_back(std::move(sink)); }
  void consume(const Frame& f);
  void replay(const Frame& f);         // a resumed run's earlier columns and exits: trackers and history only
  analysis::RunWaves finish();         // final reports; sinks closed
  WaveTrackers trackers() const { return {flow_, static_front_}; }
  const std::vector<double>& exit_times_s() const { return exit_times_s_; }
  std::int64_t frames_drawn() const { return frames_drawn_; }

 private:
  void add_columns(const Frame& f);
  analysis::WaveTracker flow_, static_front_;
  std::vector<std::unique_ptr<FrameSink>> sinks_;
  std::vector<double> exit_times_s_;
  std::int64_t frames_drawn_ = 0;
};

}  // namespace silo::app
