#include "app/run/thread_tuner.h"

#include <algorithm>
#include <cstdio>

namespace silo::app {

ThreadTuner::ThreadTuner(int max_threads, std::int64_t drain_steps) : max_threads_(max_threads), threads_(max_threads) {
  // Windows of 1.5 % of the drain (at least 300 steps: on the default scene that spans a drawn frame
  // or two, and the consumer's channel smooths the rest), after 1.5 % of warm-up (the first frames
  // start ffmpeg and grow the consumer's buffers). The two windows with all threads cost up to twice
  // the better count's time when a thread less wins, so they are kept short: at most ~3 % of the drain.
  window_steps_ = std::max<std::int64_t>(300, drain_steps * 15 / 1000);
  warmup_steps_ = std::max<std::int64_t>(100, drain_steps * 15 / 1000);
  if (max_threads >= 2 && drain_steps >= warmup_steps_ + 3 * window_steps_ + window_steps_) phase_ = Phase::warmup;
}

void ThreadTuner::start_window(Phase p, std::int64_t step, double particle_steps, double wall_s) {
  phase_ = p;
  window_start_step_ = step;
  window_start_ps_ = particle_steps;
  window_start_wall_ = wall_s;
  threads_ = p == Phase::window1 ? max_threads_ - 1 : max_threads_;
}

int ThreadTuner::after_chunk(std::int64_t step, double particle_steps, double wall_s) {
  if (phase_ == Phase::off || phase_ == Phase::done) return threads_;
  if (phase_ == Phase::warmup) {
    if (step >= warmup_steps_) start_window(Phase::window0, step, particle_steps, wall_s);
    return threads_;
  }
  if (step - window_start_step_ < window_steps_) return threads_;
  const int k = phase_ == Phase::window0 ? 0 : phase_ == Phase::window1 ? 1 : 2;
  const double ps = particle_steps - window_start_ps_;
  cost_[k] = ps > 0 ? (wall_s - window_start_wall_) / ps : 0.0;
  if (k < 2) {
    start_window(k == 0 ? Phase::window1 : Phase::window2, step, particle_steps, wall_s);
  } else {
    const double all = 0.5 * (cost_[0] + cost_[2]);
    threads_ = cost_[1] > 0 && cost_[1] < (1.0 - kMargin) * all ? max_threads_ - 1 : max_threads_;
    phase_ = Phase::done;
  }
  return threads_;
}

std::string ThreadTuner::report() const {
  char b[224];
  if (phase_ != Phase::done) {
    std::snprintf(b, sizeof b, "%d thread%s (not measured)", threads_, threads_ == 1 ? "" : "s");
    return b;
  }
  std::snprintf(b, sizeof b, "%d thread%s: measured %.3g / %.3g / %.3g ns per particle-step with %d / %d / %d threads",
                threads_, threads_ == 1 ? "" : "s", 1e9 * cost_[0], 1e9 * cost_[1], 1e9 * cost_[2], max_threads_, max_threads_ - 1, max_threads_);
  return b;
}

}  // namespace silo::app
