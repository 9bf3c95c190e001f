// ThreadTuner: the simulation's thread count for a run, chosen by measuring it, not by rule.
//
// On a machine with few cores the simulation's OpenMP team shares them with the run's consumer
// thread (tracker, store, drawing, PNG, VTK files) and with ffmpeg. A fork-join team runs at the
// pace of its slowest thread, so a team of all cores that one of those preempts stalls at every
// barrier; a team of one thread less leaves them a core. Which is faster depends on the scene and
// the outputs (measured on 2 cores: the default scene with its movie runs its drain in 4.5 s with
// one thread and 7.2 s with two; the paper scene's 1 s drain in 9.4 s with one and 6.9 s with two),
// so the run measures it: after a warm-up it steps a window with all threads, one with a thread
// less, and one with all again, compares the wall time per particle-step of the middle window with
// the mean of the outer two, and keeps the faster count for the rest of the run. The result does
// not change: every bit is the same for any thread count (sim/neighbor_list.h).
#pragma once
#include <cstdint>
#include <string>

namespace silo::app {

class ThreadTuner {
 public:
  // max_threads: the team of all cores; drain_steps: the run's length in steps. A run too short to
  // spend three windows on (or with max_threads < 2) is not tuned: threads() stays max_threads.
  ThreadTuner(int max_threads, std::int64_t drain_steps);
  // After each stepping chunk: the step reached, the particle-steps done in total and the wall time
  // (s, any origin). Returns the thread count for the next chunk.
  int after_chunk(std::int64_t step, double particle_steps, double wall_s);
  int threads() const { return threads_; }
  bool tuning() const { return phase_ != Phase::done && phase_ != Phase::off; }
  bool decided() const { return phase_ == Phase::done; }
  // Wall time per particle-step in the three windows (s; 0 until measured).
  double window_cost_s(int k) const { return cost_[k]; }
  // One line for the log and the summary: what was measured and chosen.
  std::string report() const;

  static constexpr double kMargin = 0.03;  // a thread less must win by this share to be chosen

 private:
  enum class Phase { off, warmup, window0, window1, window2, done };
  void start_window(Phase p, std::int64_t step, double particle_steps, double wall_s);
  int max_threads_, threads_;
  std::int64_t warmup_steps_ = 0, window_steps_ = 0, window_start_step_ = 0;
  double window_start_ps_ = 0, window_start_wall_ = 0;
  double cost_[3] = {0, 0, 0};
  Phase phase_ = Phase::off;
};

}  // namespace silo::app
