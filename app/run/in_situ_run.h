// InSituRun: the one owner of an in-situ run. It holds the engine, the spacetime sampler (built
// here, from the scene, and nowhere else) and one schedule of events, and advance(until) steps the
// engine from event to event: a spacetime sample, a drawn frame, a data-only frame, a checkpoint, a
// packing (φ) snapshot, the end of the drain or a requested stop. Every published Frame goes to the
// feeds in order (the run command's channel, the GUI's tracker and history, accuracy's column
// collector). `silo run`, `silo gui`, `silo bench` and `silo accuracy` are set-up code around it.
//
// At each point the stepping reaches, in this order: the sample (if one is due), the packing
// snapshots due, then either the final frame (at the end, on a stop, or at the state a SimError
// left) or the frames due there. The stepping is cut only at event points, so the same schedule
// always takes the same chunks: the particle-step count (particles leave between chunks) and the
// state are the same run after run. Only the engine's stepping and the sampling are timed.
#pragma once
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "analysis/packing.h"
#include "analysis/spacetime.h"
#include "app/frame.h"
#include "app/scene.h"

namespace silo::sim {
class Engine;
}

namespace silo::app {

// When things happen, in the engine's steps (0 = the opening).
struct RunSchedule {
  static constexpr std::int64_t kNoEnd = std::numeric_limits<std::int64_t>::max();
  std::int64_t end_step = kNoEnd;            // the end of the drain (kNoEnd: until the caller stops advancing)
  int sample_every = 1;                      // a spacetime sample every this many steps after sample_origin
  std::int64_t sample_origin = 0;
  bool sample_at_start = false;              // also sample the state the run starts from
  bool sample_at_end = false;                // also sample at end_step when it is not a sample step
  std::vector<std::int64_t> draw_steps;      // drawn frames (sorted; those before the start are skipped)
  std::int64_t data_every = 0;               // data-only frames at multiples of this (0 = none)
  std::int64_t checkpoint_every = 0;         // a checkpoint in the frames at multiples of this after the start,
                                             // and in the final frame (0 = none)
  std::vector<std::int64_t> packing_steps;   // bulk packing measured at these (sorted; those before the start skipped)
  std::function<bool()> stop;                // a requested stop, checked at every point (empty = never)
};

class InSituRun {
 public:
  using FrameFeed = std::function<void(Frame)>;

  InSituRun(const Scene& scene, std::unique_ptr<sim::Engine> engine, RunSchedule schedule);
  ~InSituRun();

  void add_feed(FrameFeed feed) { feeds_.push_back(std::move(feed)); }
  // Called after every stepping chunk (progress lines).
  std::function<void(const InSituRun&)> after_chunk;

  // Steps up to until_step (at most to the end), event to event. The first call also handles the
  // starting point. A SimError ends the run: error() says why, and a final frame keeps that state.
  void advance(std::int64_t until_step);
  // The end was reached, a stop was requested, or the engine failed.
  bool finished() const { return finished_; }
  bool stopped() const { return stopped_; }
  const std::string& error() const { return error_; }

  sim::Engine& engine() { return *engine_; }
  const sim::Engine& engine() const { return *engine_; }
  std::int64_t step() const;
  const RunSchedule& schedule() const { return schedule_; }
  const std::vector<double>& heights_m() const { return sampler_.heights_m(); }
  // The packings measured at the schedule's packing steps, in order.
  const std::vector<analysis::PackingStats>& packings() const { return packings_; }

  double particle_steps() const { return particle_steps_; }      // Σ particles × steps stepped
  double stepping_wall_s() const { return stepping_wall_s_; }    // wall time inside Engine::step
  double sampling_wall_s() const { return sampling_wall_s_; }    // wall time of the spacetime samples

 private:
  void at_point(bool start);
  std::int64_t next_target(std::int64_t until) const;
  bool sample_due(bool start) const;
  void sample();
  void measure_packings();
  void publish(bool draw, bool final);
  void end_with_final_frame(bool draw);

  sim::SimConfig cfg_;                       // the scene's (what the packing is measured against)
  std::unique_ptr<sim::Engine> engine_;
  RunSchedule schedule_;
  analysis::SpacetimeSampler sampler_;
  std::vector<FrameFeed> feeds_;
  std::vector<analysis::PackingStats> packings_;
  std::int64_t first_step_ = 0;
  std::size_t next_draw_ = 0, next_packing_ = 0, exits_published_ = 0;
  bool started_ = false, finished_ = false, stopped_ = false;
  std::string error_;
  double particle_steps_ = 0, stepping_wall_s_ = 0, sampling_wall_s_ = 0;
};

}  // namespace silo::app
