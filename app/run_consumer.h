// RunConsumer: everything that happens to a Frame after the simulation thread publishes it:
// the wave tracker takes the new spacetime columns, the store appends them with the exits and
// the frame, the renderer draws the frame to PNG / MP4. It runs on the consumer thread (or
// inline); it never touches the engine.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "analysis/wave_tracker.h"
#include "app/frame.h"
#include "app/scene.h"

namespace silo::app {

class FrameSink {  // a store or a renderer
 public:
  virtual ~FrameSink() = default;
  virtual void consume(const Frame& f, const analysis::WaveTracker& tracker) = 0;
  virtual void finish(const analysis::WaveReport& report) = 0;   // close valid files
  virtual void replay(const Frame&) {}   // data from before a --resume (already stored): update history only
};

class RunConsumer {
 public:
  RunConsumer(const Scene& scene, std::vector<double> heights_m);
  void add_sink(std::unique_ptr<FrameSink> sink) { sinks_.push_back(std::move(sink)); }
  void consume(const Frame& f);
  void replay(const Frame& f);         // a resumed run's earlier columns and exits: tracker and history only
  analysis::WaveReport finish();       // final report; sinks closed
  const analysis::WaveTracker& tracker() const { return tracker_; }
  const std::vector<double>& exit_times_s() const { return exit_times_s_; }
  std::int64_t frames_drawn() const { return frames_drawn_; }

 private:
  analysis::WaveTracker tracker_;
  std::vector<std::unique_ptr<FrameSink>> sinks_;
  std::vector<double> exit_times_s_;
  std::int64_t frames_drawn_ = 0;
};

}  // namespace silo::app
