// Frame: what the simulation thread publishes to the consumers (tracker, store, renderer).
// An immutable copy made at the boundary; nothing in it points into the engine.
#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include "analysis/spacetime.h"
#include "sim/checkpoint.h"
#include "sim/exit_record.h"
#include "sim/snapshot.h"

namespace silo::app {

struct Frame {
  double time_s = 0;                             // simulated time since the opening
  std::int64_t step = 0;
  bool draw = false;                             // a frame to render / store (else only data)
  bool final = false;                            // the last frame of the run
  std::shared_ptr<const sim::Snapshot> snapshot; // particle state (set when draw)
  std::shared_ptr<const sim::Checkpoint> checkpoint;  // full state for --resume (every checkpoint interval)
  std::vector<analysis::Column> columns;         // spacetime columns sampled since the previous frame
  std::vector<sim::ExitRecord> exits;            // particles that left since the previous frame
  std::int64_t discharged = 0;                   // total so far
  std::int64_t particles_left = 0;
};

}  // namespace silo::app
