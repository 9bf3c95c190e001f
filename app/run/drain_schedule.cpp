#include "app/run/drain_schedule.h"

#include <algorithm>
#include <cmath>

#include "app/sampling.h"

namespace silo::app {

std::vector<std::int64_t> frame_steps(const Scene& s) {
  std::vector<std::int64_t> out;
  const double dt = s.sim.dt_s, end = s.sim.drain_time_s;
  if (s.output.frame_interval_s > 0)
    for (int k = 0; k * s.output.frame_interval_s <= end + 1e-12; ++k) out.push_back(std::llround(k * s.output.frame_interval_s / dt));
  for (double t : s.output.frame_times_s)
    if (t <= end) out.push_back(std::llround(t / dt));
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

RunSchedule drain_schedule(const Scene& s, bool resumed) {
  RunSchedule r;
  const double dt = s.sim.dt_s;
  r.end_step = std::llround(s.sim.drain_time_s / dt);
  r.sample_every = sample_every_steps(s);
  r.sample_at_start = !resumed;
  r.draw_steps = frame_steps(s);
  r.data_every = std::max<std::int64_t>(1, std::llround(kDataFrameInterval_s / dt));
  r.checkpoint_every = std::max<std::int64_t>(1, std::llround(s.output.checkpoint_interval_s / dt));
  r.packing_steps = {r.end_step / 2};
  return r;
}

}  // namespace silo::app
