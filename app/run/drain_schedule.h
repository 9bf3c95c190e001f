// The schedule of `silo run`'s drain: a sample every sample_every_steps(scene), the frames of
// output.frame_interval_s and output.frame_times_s, a data-only frame every 0.05 s (columns and
// exits reach the store and the tracker at least that often), a checkpoint every
// output.checkpoint_interval_s, the packing measured at mid-drain, the end at protocol.drain_time_s.
#pragma once
#include <cstdint>
#include <vector>

#include "app/run/in_situ_run.h"
#include "app/scene.h"

namespace silo::app {

inline constexpr double kDataFrameInterval_s = 0.05;

// Step numbers (after the opening) at which frames are drawn: k * frame_interval and frame_times_s.
std::vector<std::int64_t> frame_steps(const Scene& s);

// resumed: the run continues a stored one, whose sample at the starting step is already stored.
RunSchedule drain_schedule(const Scene& s, bool resumed);

}  // namespace silo::app
