// Cost of one spacetime sample and of one tracker column (not a test: prints timings).
// Usage: silo_analysis_bench [particles=30000] [bins=700] [repeats=200]   (CPU time per call)
// The paper silo: 30,000 particles, 700 bins of 1 d. Compare the sample cost with the step time of
// `silo bench` (sampling runs every sample interval, i.e. every tens of steps).
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "analysis/spacetime.h"
#include "analysis/wave_tracker.h"

namespace {
// CPU time of this process, s (wall time is meaningless on a shared, loaded machine).
double cpu_s() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}
}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 30000;
  const int bins = argc > 2 ? std::atoi(argv[2]) : 700;
  const int repeats = argc > 3 ? std::atoi(argv[3]) : 200;
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> uy(0.0, 0.9 * bins), uv(-3.0, 1.0);
  std::vector<double> y(n), vy(n), r(n, 0.5);
  for (int i = 0; i < n; ++i) y[i] = uy(rng), vy[i] = uv(rng);
  silo::analysis::SpacetimeSampler sampler(bins, 1.0, 63.1, 1.1);
  const double t0 = cpu_s();
  for (int k = 0; k < repeats; ++k) sampler.sample(k * 1e-3, y, vy, r);
  const double sample_s = (cpu_s() - t0) / repeats;
  std::printf("sample: %d particles, %d bins: %.1f us per sample, %.2f ns per particle\n", n, bins, sample_s * 1e6,
              sample_s * 1e9 / n);
  silo::analysis::WaveTracker tracker(sampler.heights_m());
  const auto cols = sampler.take_new_columns();
  const double t1 = cpu_s();
  for (const auto& c : cols) tracker.add_column(c);
  const double col_s = (cpu_s() - t1) / cols.size();
  const double t2 = cpu_s();
  const auto rep = tracker.report();
  const double rep_s = cpu_s() - t2;
  std::printf("tracker: %.1f us per column (%d bins), report %.1f ms, %d fronts\n", col_s * 1e6, bins, rep_s * 1e3, rep.n_fronts);
  return 0;
}
