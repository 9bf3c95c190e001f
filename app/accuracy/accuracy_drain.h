// One drain of `silo accuracy`: an InSituRun (app/run/) of a rung's engine from the shared start
// (the reference's checkpoint at the opening), stepped for the drain time in chunks of the sample
// interval, sampling the spacetime column after each chunk (and at the end), with bulk φ measured
// at a few snapshots. Only the stepping is timed (steady_clock), so the speed-up compares the
// engines, not the measuring.
//
// A Drain advances in windows (advance(until_s)), so the command can interleave the rungs: each
// takes the next window of simulated time in turn, and a change in the load of a shared machine
// (other builds, benchmarks) falls on every rung alike instead of on whichever ran at the time.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "analysis/spacetime.h"
#include "app/accuracy/accuracy_metrics.h"
#include "app/progress.h"
#include "app/run/in_situ_run.h"
#include "app/scene.h"
#include "sim/checkpoint.h"

namespace silo::app {

inline constexpr int kPhiSnapshots = 4;   // bulk φ at 1/4, 2/4, 3/4 and the end of the drain, averaged

struct DrainSettings {
  double drain_s = 0;                      // simulated seconds after the opening
  double sample_interval_s = 0;            // the reference's, rounded to whole steps of each rung's dt
  std::string label;                       // warning prefix, e.g. "contact_dt"
};

struct DrainRun {
  double dt_s = 0;                         // the rung's step
  std::int64_t steps = 0;                  // steps taken
  int sample_every_steps = 0;              // steps between spacetime samples
  double wall_s = 0;                       // wall time of the stepping alone
  std::vector<double> window_wall_s;       // the same, per advance() call (one per interleaving window)
  double particle_steps = 0;               // Σ particles × steps
  std::int64_t discharged = 0;             // particles that left
  double max_overlap_ratio = 0;            // largest δ/R seen
  DrainMeasures measures;                  // discharge, waves, φ, field
  std::string error;                       // the SimError that stopped it (then measures are partial)
};

class Drain {
 public:
  // The rung's engine from start (throws what the engine's constructor throws for a refused config).
  Drain(const Scene& scene, const sim::Checkpoint& start, const DrainSettings& s, Progress& progress);
  ~Drain();
  // Steps up to the last whole step at or before until_s (and at most to the drain's end).
  void advance(double until_s);
  // True when the drain has reached its end or failed.
  bool done() const { return run_.finished(); }
  // Simulated time reached, s.
  double time_s() const;
  // Particles still in the silo.
  std::size_t particle_count() const;
  // The measurements (call once, when done).
  DrainRun finish();

 private:
  Scene scene_;
  DrainSettings s_;
  InSituRun run_;
  std::vector<analysis::Column> columns_;  // every sampled column, collected from the run's frames
  std::vector<double> window_wall_s_;
};

}  // namespace silo::app
