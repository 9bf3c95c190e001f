// RSS of a StoreWriter that writes many frames, spacetime columns and checkpoints: which part of a long
// run's store grows (docs/hardening.md, "Where HDF5's share grows"). Not a test: run it by hand.
//
//   build/tests/app/silo_store_rss_bench STEPS [FRAMES_ON CHECKPOINTS_ON SPACETIME_ON [FILE]]
//
// Each step appends 4 spacetime columns of 120 bins, one 4000-particle frame and (every 8th step) a
// checkpoint, as chosen by the 0/1 flags, and flushes; it prints "step RSS_kB" every 1000 steps.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <span>
#include <string>
#include <vector>

#include "app/store/store_writer.h"
#include "store_test_util.h"

namespace {
long rss_kb() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  return -1;
}
bool flag(int argc, char** argv, int i) { return argc <= i || argv[i][0] == '1'; }
}  // namespace

int main(int argc, char** argv) {
  using namespace silo::store;
  const int steps = argc > 1 ? std::atoi(argv[1]) : 20000;
  const bool frames = flag(argc, argv, 2), checkpoints = flag(argc, argv, 3), spacetime = flag(argc, argv, 4);
  const std::string path = argc > 5 ? argv[5] : "/tmp/silo_store_rss_bench.h5";
  StoreWriter w(path, {});
  const auto snapshot = test::make_snapshot(4000, 1);
  const auto checkpoint = test::make_checkpoint(4000, 9000, 50, 2);
  std::vector<double> heights(120), t(4), vy(4 * 120, -1.0), phi(4 * 120, 0.5);
  for (std::size_t j = 0; j < heights.size(); ++j) heights[j] = static_cast<double>(j) + 0.5;
  for (int step = 0; step < steps; ++step) {
    for (int k = 0; k < 4; ++k) t[k] = step * 4 + k;
    if (spacetime)
      w.append_spacetime_columns(t, step == 0 ? std::span<const double>(heights) : std::span<const double>{}, vy, phi);
    if (frames) (void)w.write_frame(snapshot);
    if (checkpoints && step % 8 == 0) w.write_checkpoint(checkpoint);
    w.flush();
    if (step % 1000 == 0) std::printf("%d %ld\n", step, rss_kb()), std::fflush(stdout);
  }
  w.close();
  std::remove(path.c_str());
}
