// Issue 15, "huge values" and leftovers: the memory a run needs is estimated and refused before it is
// allocated; long text and floods of unknown keys are cut short; stale frames and a killed settle's
// temporary cache file do not linger.
#include <gtest/gtest.h>
#include <malloc.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include "analysis/wave_tracker.h"
#include "app/memory_budget.h"
#include "app/packing_cache.h"
#include "app/sampling.h"
#include "app/store/store_probe.h"
#include "app/thinned_record.h"
#include "app/scene_file.h"
#include "cli_support.h"

namespace fs = std::filesystem;
using namespace silo::app;
using silo::test::fresh_dir;
using silo::test::run_silo;
using silo::test::run_silo_raw;
using silo::test::tiny;

namespace {

double heap_bytes() {
  const struct mallinfo2 m = mallinfo2();
  return static_cast<double>(m.uordblks) + static_cast<double>(m.hblkhd);
}

const MemoryItem& item_named(const MemoryEstimate& e, const std::string& start) {
  for (const auto& i : e.items)
    if (i.what.rfind(start, 0) == 0) return i;
  throw std::runtime_error("no memory item " + start);
}

}  // namespace

// The trackers' part is extrapolated from 256 and 512 bins; built at 3000 bins they must take what the
// line says (within 10 %), or the estimate is not linear where it claims to be.
TEST(MemoryBudget, TheTrackersEstimateMatchesTheirHeapAtThreeThousandBins) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer's allocator is invisible to mallinfo2; the Release suite checks this";
#endif
  Scene s = load_scene(tiny(), {"silo.height_m=3000", "particles.count=100"});
  const MemoryEstimate e = estimate_run_memory(s, false);
  const double estimated = item_named(e, "the wave trackers").bytes;
  std::vector<double> heights(3000);
  for (std::size_t j = 0; j < heights.size(); ++j) heights[j] = j + 0.5;
  const double before = heap_bytes();
  const silo::analysis::WaveTracker flow(heights, flow_wave_config(s));
  const silo::analysis::WaveTracker still(heights, static_front_config(s));
  const double measured = heap_bytes() - before;
  EXPECT_GT(measured, 10e6) << "3000 bins of two trackers should take tens of MB";
  EXPECT_NEAR(estimated / measured, 1.0, 0.1) << "estimated " << estimated << " B, built " << measured << " B";
}

TEST(MemoryBudget, ARunThatDoesNotFitIsRefusedNamingItsLargestPart) {
  Scene s = load_scene(tiny(), {"silo.height_m=100000", "particles.count=100"});
  const MemoryEstimate e = estimate_run_memory(s, true);
  EXPECT_GT(e.total_bytes(), 2e9) << "100,000 height bins of trackers and panel need gigabytes";
  const auto refusal = memory_refusal(e, 1e9);
  ASSERT_TRUE(refusal.has_value());
  EXPECT_NE(refusal->find("100000 bins"), std::string::npos) << *refusal;
  EXPECT_NE(refusal->find("1.0 GB is available"), std::string::npos) << *refusal;
  EXPECT_FALSE(memory_refusal(estimate_run_memory(load_scene(tiny()), true), 1e9).has_value())
      << "the tiny scene fits in 1 GB";
}

// End to end: the refusal comes at once (it took 149 s and then bad_alloc), exit 2, nothing written.
TEST(MemoryBudget, TheCommandLineRefusesBeforeSettling) {
  const std::string dir = fresh_dir("limits-memory");
  const auto r = silo::test::run_silo_raw("SILO_MEMORY_LIMIT_BYTES=300e6 " + silo::test::cache_env() + SILO_BINARY +
                                          std::string(" run ") + tiny() + " --set silo.height_m=20000 --no-render --out " + dir);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("this run needs about"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("the wave trackers (20000 height bins"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("settle"), std::string::npos) << "refused before settling:\n" << r.output;
}

TEST(Limits, AFloodOfUnknownKeysIsListedUpToACap) {
  const std::string dir = fresh_dir("limits-keys");
  fs::create_directories(dir);
  const std::string file = dir + "/many.toml";
  {
    std::ofstream f(file);
    for (int k = 0; k < 5000; ++k) f << "unknown_" << k << " = 1\n";
  }
  const auto r = run_silo("run " + file + " --no-render --out " + dir + "/out");
  EXPECT_EQ(r.code, 2) << r.output.substr(0, 2000);
  EXPECT_NE(r.output.find("... and 4980 more problems (5000 in all)"), std::string::npos) << r.output.substr(0, 3000);
  EXPECT_LT(std::count(r.output.begin(), r.output.end(), '\n'), 40) << "at most 20 listed";
}

TEST(Limits, AHugeNameIsRefusedAndNotEchoedInFull) {
  const std::string name(5000, 'n');
  const auto r = run_silo("run " + tiny() + " --set name=" + name + " --no-render --out " + fresh_dir("limits-name"));
  EXPECT_EQ(r.code, 2) << r.output.substr(0, 500);
  EXPECT_NE(r.output.find("at most 200 characters"), std::string::npos) << r.output.substr(0, 500);
  EXPECT_NE(r.output.find(" characters): at most 200 characters"), std::string::npos) << r.output.substr(0, 500);
  EXPECT_LT(r.output.size(), 1000u) << "the value is cut in the message";
}

// A second run into the same folder used to leave the first run's extra frames beside its own.
TEST(Limits, ARunIntoAUsedFolderRemovesTheEarlierFrames) {
  const std::string dir = fresh_dir("limits-stale");
  fs::create_directories(dir + "/frames");
  for (const char* n : {"frame_000000.png", "frame_000999.png"}) std::ofstream(dir + "/frames/" + n) << "old";
  std::ofstream(dir + "/frames/notes.txt") << "mine";
  const auto r = run_silo("run " + tiny() + " --set protocol.drain_time_s=0.05 --set output.movie=false --out " + dir);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("removed 2 PNG frames of an earlier run"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir + "/frames/frame_000999.png"));
  EXPECT_TRUE(fs::exists(dir + "/frames/frame_000000.png")) << "the new run's first frame";
  EXPECT_TRUE(fs::exists(dir + "/frames/notes.txt")) << "only silo's own frame files are removed";
}

// A settle killed while writing the cache left NAME.tmpPID behind for ever.
TEST(Limits, OrphanedCacheTemporariesAreRemovedAndLiveOnesKept) {
  const std::string dir = fresh_dir("limits-cache");
  fs::create_directories(dir);
  const pid_t child = fork();
  if (child == 0) _exit(0);
  int status = 0;
  waitpid(child, &status, 0);  // a process that is certainly gone
  const std::string dead = dir + "/settled-abc.bin.tmp" + std::to_string(child);
  const std::string live = dir + "/settled-def.bin.tmp" + std::to_string(getpid());
  const std::string other = dir + "/settled-abc.bin";
  for (const auto& p : {dead, live, other}) std::ofstream(p) << "x";
  EXPECT_EQ(remove_orphaned_temporaries(dir), 1);
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_TRUE(fs::exists(live)) << "this process is alive: its temporary may be in use";
  EXPECT_TRUE(fs::exists(other));
}

// `silo run /dev/zero` read for ever; a device or a pipe is refused unread.
TEST(Limits, ADeviceAsTheSceneIsRefusedUnread) {
  const auto r = run_silo("run /dev/zero --no-render --out " + fresh_dir("limits-dev"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("/dev/zero: not a regular file"), std::string::npos) << r.output;
}

// Fewer than 8 height bins were refused by the wave tracker only after the settle ("WaveTracker: need at
// least 8 increasing height bins", found while making the fuzzers' seeds).
TEST(Limits, TooFewHeightBinsAreRefusedBeforeSettling) {
  const auto r = run_silo("run " + tiny() + " --set silo.height_m=12 --set output.bin_height_m=2 --no-render --out " +
                          fresh_dir("limits-bins"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("leave at least 8 height bins in the silo (at most silo.height_m / 8 = 1.5 m)"), std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("settle"), std::string::npos) << r.output;
}

// Debian's HDF5 1.10.8 segfaults on this mutation of a real run.h5 (found by fuzz/fuzz_store.cpp: a
// SEGV in H5A__close). Read in a child first (app/store/store_probe.h), it is a message, not a crash of
// silo; and the commands whose own reads survive it (silo analyze here) still work.
TEST(Limits, AFileThatCrashesHdf5IsRefusedAndAnalyzeStillReadsWhatItCan) {
  const std::string file = std::string(SILO_SOURCE_DIR) + "/tests/data/damaged/hdf5_segv_in_H5A__close.h5";
  const auto crash = silo::store::crash_reading(file);
  ASSERT_TRUE(crash.has_value()) << "the whole file should crash HDF5 in the child";
  EXPECT_NE(crash->find("HDF5 crashed reading it (signal 11"), std::string::npos) << *crash;
  EXPECT_FALSE(silo::store::crash_reading(file, silo::store::read_for_analysis).has_value());
  const auto r = run_silo("analyze " + file);
  EXPECT_EQ(r.code, 0) << r.output;
}

// On this mutation (found by fuzz/fuzz_store.cpp: a damaged global heap behind a string attribute of
// /scene) Debian's HDF5 reads for ever inside H5HG_read. The child that reads it first is killed at its
// time limit and the file is refused; `silo analyze`, whose own reads meet the same attribute, exits 2.
TEST(Limits, AFileOnWhichHdf5NeverFinishesIsRefusedAtTheTimeLimit) {
  const std::string file = std::string(SILO_SOURCE_DIR) + "/tests/data/damaged/hdf5_hangs_in_H5HG_read.h5";
  const auto start = std::chrono::steady_clock::now();
  const auto stuck = silo::store::crash_reading(file, silo::store::read_for_analysis, 1.0);
  const double took_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_TRUE(stuck.has_value()) << "HDF5 should not finish reading this file";
  EXPECT_NE(stuck->find("HDF5 did not finish reading it within 1 s"), std::string::npos) << *stuck;
  EXPECT_LT(took_s, 10.0) << "the child should be killed at its limit";
  EXPECT_GT(silo::store::read_time_limit_s(240'000'000), 50.0) << "a 240 MB file gets more than 50 s";
  const auto r = run_silo_raw("SILO_READ_TIME_LIMIT_S=1 " + std::string(SILO_BINARY) + " analyze " + file);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("did not finish reading it within 1 s"), std::string::npos) << r.output;
}

// spacetime.vti is written from a record kept in memory; before it was thinned, a long drain grew the
// run (bench/soak.sh: 419 s of the default scene's drain took RSS from 227 to 408 MB). The estimate
// counts the record, capped at 4096 columns however long the drain, and it is gone with output.vtk = false.
TEST(MemoryBudget, TheSpacetimeImageRecordIsCountedAndCapped) {
  const Scene s = load_scene(tiny(), {"protocol.drain_time_s=100000"});
  const double n_bins = std::round(s.sim.height_m / s.output.bin_height_m);
  const MemoryEstimate e = estimate_run_memory(s, false);
  const double record = item_named(e, "the spacetime.vti record").bytes;
  EXPECT_NEAR(record / (2 * 4096 * silo::app::ThinnedRecord::bytes_per_column(static_cast<std::size_t>(n_bins), 3)), 1.0, 1e-9);
  const MemoryEstimate longer = estimate_run_memory(load_scene(tiny(), {"protocol.drain_time_s=1000000"}), false);
  EXPECT_EQ(item_named(longer, "the spacetime.vti record").bytes, record) << "capped: ten times the drain, the same record";
  const MemoryEstimate without = estimate_run_memory(load_scene(tiny(), {"protocol.drain_time_s=100000", "output.vtk=false"}), false);
  for (const auto& item : without.items) EXPECT_EQ(item.what.find("spacetime.vti"), std::string::npos) << item.what;
}
