// The thread tuner (app/run/thread_tuner.h) on synthetic timings: the windows it steps, the counts it
// asks for in each, and the choice from their cost per particle-step.
#include <gtest/gtest.h>

#include "app/run/thread_tuner.h"

namespace silo::app {
namespace {

// Drives a tuner through a run of `steps` steps in chunks of 10 steps of 1000 particles, where a
// particle-step costs cost(threads) seconds; returns the thread count asked for at each chunk.
template <class Cost>
std::vector<int> drive(ThreadTuner& t, std::int64_t steps, Cost cost) {
  std::vector<int> asked;
  double wall = 0, ps = 0;
  int threads = t.threads();
  for (std::int64_t s = 10; s <= steps; s += 10) {
    ps += 10 * 1000.0;
    wall += 10 * 1000.0 * cost(threads);
    threads = t.after_chunk(s, ps, wall);
    asked.push_back(threads);
  }
  return asked;
}

TEST(ThreadTuner, ChoosesAThreadLessWhenItIsMeasuredFaster) {
  ThreadTuner t(2, 20000);  // windows of 300 steps after 300 of warm-up
  const auto asked = drive(t, 20000, [](int n) { return n == 2 ? 70e-9 : 40e-9; });
  EXPECT_TRUE(t.decided());
  EXPECT_EQ(t.threads(), 1);
  EXPECT_NEAR(t.window_cost_s(0), 70e-9, 1e-12);
  EXPECT_NEAR(t.window_cost_s(1), 40e-9, 1e-12);
  EXPECT_NEAR(t.window_cost_s(2), 70e-9, 1e-12);
  // Warm-up and the first window with 2, the second with 1, the third with 2, then 1 to the end.
  EXPECT_EQ(asked[10], 2);
  EXPECT_EQ(asked[29 + 30], 1);  // inside the second window (steps 600-900)
  EXPECT_EQ(asked[29 + 60], 2);  // inside the third (900-1200)
  EXPECT_EQ(asked.back(), 1);
  EXPECT_NE(t.report().find("1 thread:"), std::string::npos) << t.report();
}

TEST(ThreadTuner, KeepsAllThreadsWhenTheyAreFasterOrTheGainIsWithinTheMargin) {
  ThreadTuner faster(2, 20000);
  drive(faster, 20000, [](int n) { return n == 2 ? 28e-9 : 36e-9; });
  EXPECT_TRUE(faster.decided());
  EXPECT_EQ(faster.threads(), 2);
  ThreadTuner close(2, 20000);
  drive(close, 20000, [](int n) { return n == 2 ? 40e-9 : 39.2e-9; });  // 2 % better: below the 3 % margin
  EXPECT_EQ(close.threads(), 2);
}

TEST(ThreadTuner, DriftAcrossTheWindowsIsAveragedOut) {
  // The cost rises steadily (particles speed up, lists rebuild more often); the middle window is
  // compared with the mean of the windows before and after it, so the rise alone chooses nothing.
  ThreadTuner t(2, 20000);
  std::int64_t chunk = 0;
  drive(t, 20000, [&](int) { return 40e-9 * (1.0 + 0.001 * static_cast<double>(chunk++)); });
  EXPECT_TRUE(t.decided());
  EXPECT_EQ(t.threads(), 2);
}

TEST(ThreadTuner, ShortRunsAndOneCoreAreNotTuned) {
  ThreadTuner short_run(2, 1000);
  EXPECT_FALSE(short_run.tuning());
  const auto asked = drive(short_run, 1000, [](int n) { return n == 2 ? 70e-9 : 40e-9; });
  for (int n : asked) EXPECT_EQ(n, 2);
  ThreadTuner one(1, 100000);
  EXPECT_FALSE(one.tuning());
  EXPECT_EQ(one.threads(), 1);
  EXPECT_NE(one.report().find("not measured"), std::string::npos);
}

}  // namespace
}  // namespace silo::app
