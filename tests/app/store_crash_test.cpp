// A writer killed with SIGKILL leaves a readable file holding exactly what it had flushed.
// A forked child writes and flushes, reports each flush through a pipe, stages more without flushing
// and then waits; the parent kills it and reads the file back.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <optional>
#include <random>
#include <stdexcept>

#include "app/store/store_error.h"
#include "app/store/store_reader.h"
#include "app/store/store_writer.h"
#include "store_test_util.h"

namespace silo::store {
namespace {

using test::awkward_doubles;
using test::bitwise_equal;
using test::ScratchDir;

constexpr std::size_t kHeights = 16;
constexpr std::size_t kColumnsPerBatch = 5;
const std::vector<double> kBinHeights = awkward_doubles(kHeights, 99);

// Batch b of the spacetime data, the same in child and parent.
struct Batch {
  std::vector<double> time_s, vy, phi;
};
Batch batch(std::size_t b) {
  return {awkward_doubles(kColumnsPerBatch, 1000 + b), awkward_doubles(kColumnsPerBatch * kHeights, 2000 + b),
          awkward_doubles(kColumnsPerBatch * kHeights, 3000 + b)};
}

// What the child does after creating the writer; it reports through `report(char)`.
enum class Script {
  FlushThenStage,  // flush kFlushed batches (+ exits, + a checkpoint), then stage more and wait
  SceneOnly,       // create the file and wait
};
constexpr std::size_t kFlushed = 4;

[[noreturn]] void child_main(const std::filesystem::path& path, Script script, int fd) {
  auto report = [fd](char c) {
    if (::write(fd, &c, 1) != 1) ::_exit(3);
  };
  try {
    StoreWriter w(path, {{"particles.count", std::int64_t{42}}});
    if (script == Script::FlushThenStage) {
      for (std::size_t b = 0; b < kFlushed; ++b) {
        const Batch d = batch(b);
        w.append_spacetime_columns(d.time_s, kBinHeights, d.vy, d.phi);
        w.append_exits(std::vector<std::int32_t>{static_cast<std::int32_t>(b)}, std::vector<double>{0.5 * b});
        if (b == 1) w.write_checkpoint(test::make_checkpoint(20, 30, 2, 1));
        w.flush();
        report('F');
      }
      // Staged, never flushed: none of this may be on disk, and none of it may damage what is.
      const Batch d = batch(kFlushed);
      w.append_spacetime_columns(d.time_s, {}, d.vy, d.phi);
      w.append_exits(std::vector<std::int32_t>{99}, std::vector<double>{9.9});
      w.write_frame(test::make_snapshot(100, 5));
      w.write_checkpoint(test::make_checkpoint(25, 10, 3, 2));
    }
    report('S');
    for (;;) ::pause();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "child: %s\n", e.what());
    ::_exit(2);
  }
}

// Fork a writer child running `script`, wait for its 'S', SIGKILL it; returns the number of 'F' reports.
int run_and_kill(const std::filesystem::path& path, Script script) {
  int fds[2];
  EXPECT_EQ(::pipe(fds), 0);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    child_main(path, script, fds[1]);
  }
  ::close(fds[1]);
  int flushes = 0;
  char c = 0;
  while (::read(fds[0], &c, 1) == 1 && c != 'S') flushes += c == 'F';
  ::close(fds[0]);
  EXPECT_EQ(c, 'S') << "the child died before reporting";
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "child status " << status;
  return flushes;
}

TEST(StoreCrash, KilledWriterLeavesExactlyTheFlushedData) {
  ScratchDir dir;
  const auto path = dir.file("run.h5");
  ASSERT_EQ(run_and_kill(path, Script::FlushThenStage), static_cast<int>(kFlushed));

  std::optional<StoreReader> reader(std::in_place, path);  // must open: the file is consistent
  const StoreReader& r = *reader;
  // Spacetime: exactly kFlushed batches of 5 columns, bit for bit; the staged 5th batch is absent.
  const SpacetimeData st = r.read_spacetime();
  ASSERT_EQ(st.times(), kFlushed * kColumnsPerBatch);
  std::vector<double> t, vy, phi;
  for (std::size_t b = 0; b < kFlushed; ++b) {
    const Batch d = batch(b);
    t.insert(t.end(), d.time_s.begin(), d.time_s.end());
    vy.insert(vy.end(), d.vy.begin(), d.vy.end());
    phi.insert(phi.end(), d.phi.begin(), d.phi.end());
  }
  EXPECT_TRUE(bitwise_equal(st.time_s, t));
  EXPECT_TRUE(bitwise_equal(st.height_m, kBinHeights));
  EXPECT_TRUE(bitwise_equal(st.vy_m_per_s, vy));
  EXPECT_TRUE(bitwise_equal(st.phi, phi));
  // Exits: the flushed 0..3, not the staged 99.
  EXPECT_EQ(r.read_exits().tag, (std::vector<std::int32_t>{0, 1, 2, 3}));
  // The staged frame is not there; the flushed checkpoint is, not the staged replacement.
  EXPECT_TRUE(r.list_frames().empty());
  ASSERT_TRUE(r.has_checkpoint());
  EXPECT_EQ(test::checkpoint_difference(r.read_checkpoint(), test::make_checkpoint(20, 30, 2, 1)), "");
  ASSERT_EQ(r.read_scene_attributes().size(), 1u);

  // The killed run can be resumed: its checkpoint was taken after 2 batches (10 columns, 2 exits).
  reader.reset();  // HDF5 refuses to open a file for writing that this process has open read-only
  StoreWriter resumed = StoreWriter::resume(path);
  EXPECT_EQ(resumed.spacetime_columns(), 2 * static_cast<std::int64_t>(kColumnsPerBatch));
  EXPECT_EQ(resumed.exits(), 2);
}

// Killed right after the constructor: a valid file with the scene and nothing else.
TEST(StoreCrash, KilledRightAfterCreationHasTheScene) {
  ScratchDir dir;
  const auto path = dir.file("run.h5");
  ASSERT_EQ(run_and_kill(path, Script::SceneOnly), 0);
  StoreReader r(path);
  EXPECT_EQ(r.read_scene_attributes(), (std::vector<Attribute>{{"particles.count", std::int64_t{42}}}));
  EXPECT_FALSE(r.has_spacetime());
}

// What a kill inside flush() can do: the newest compressed vy chunk is unreadable. Emulated by
// overwriting the last chunk's bytes. With chunks of 65536 / (8 x 16) = 512 rows and 1100 rows written,
// chunks start at rows 0, 512, 1024; damaging the third leaves rows 0..1023 readable, so the reader
// returns 1024 rows (time and phi cut to match) and says so.
TEST(StoreCrash, DamagedTailChunkIsRecoveredWithAWarning) {
  ScratchDir dir;
  const auto path = dir.file("run.h5");
  const std::size_t rows = 1100;
  const std::vector<double> t = awkward_doubles(rows, 1), vy = awkward_doubles(rows * kHeights, 2),
                            phi = awkward_doubles(rows * kHeights, 3);
  { StoreWriter(path, {}).append_spacetime_columns(t, kBinHeights, vy, phi); }
  haddr_t address = 0;
  hsize_t size = 0;
  {
    hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    hid_t d = H5Dopen2(f, "/spacetime/vy", H5P_DEFAULT);
    hid_t space = H5Dget_space(d);
    hsize_t n_chunks = 0, offset[2];
    unsigned mask = 0;
    ASSERT_GE(H5Dget_num_chunks(d, space, &n_chunks), 0);
    ASSERT_EQ(n_chunks, 3u);
    ASSERT_GE(H5Dget_chunk_info(d, space, 2, offset, &mask, &address, &size), 0);
    EXPECT_EQ(offset[0], 1024u);
    H5Sclose(space);
    H5Dclose(d);
    H5Fclose(f);
  }
  {
    std::FILE* raw = std::fopen(path.c_str(), "r+b");
    ASSERT_NE(raw, nullptr);
    std::fseek(raw, static_cast<long>(address), SEEK_SET);
    const std::vector<char> junk(size, 'x');
    std::fwrite(junk.data(), 1, junk.size(), raw);
    std::fclose(raw);
  }
  const SpacetimeData st = StoreReader(path).read_spacetime();
  ASSERT_EQ(st.times(), 1024u);
  EXPECT_NE(st.warning.find("'/spacetime/vy' is unreadable from row 1024 of 1100"), std::string::npos) << st.warning;
  EXPECT_TRUE(bitwise_equal(st.time_s, std::vector<double>(t.begin(), t.begin() + 1024)));
  EXPECT_TRUE(bitwise_equal(st.vy_m_per_s, std::vector<double>(vy.begin(), vy.begin() + 1024 * kHeights)));
  EXPECT_TRUE(bitwise_equal(st.phi, std::vector<double>(phi.begin(), phi.begin() + 1024 * kHeights)));
}

// Runs `writer` in a forked child that calls its argument after each flush; SIGKILLs the child
// `delay_us` after it reported `flushes` flushes (or when it stops) and returns how many it reported.
int kill_after_flushes(int flushes, int delay_us, const std::function<void(const std::function<void()>&)>& writer) {
  int fds[2];
  if (::pipe(fds) != 0) throw std::runtime_error("pipe failed");
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    try {
      writer([fd = fds[1]] {
        const char c = 'F';
        if (::write(fd, &c, 1) != 1) ::_exit(3);
      });
    } catch (...) {
      ::_exit(2);
    }
    ::_exit(0);
  }
  ::close(fds[1]);
  int seen = 0;
  char c;
  while (seen < flushes && ::read(fds[0], &c, 1) == 1) ++seen;
  if (delay_us > 0) ::usleep(static_cast<useconds_t>(delay_us));
  ::kill(pid, SIGKILL);
  ::close(fds[0]);
  ::waitpid(pid, nullptr, 0);
  return seen;
}

// Not a unit test (random kill times; run with --gtest_also_run_disabled_tests): a child appends and
// flushes in a tight loop, the parent kills it after a random number of flushes, anywhere inside or
// between flushes, and counts how often the file is unreadable or holds fewer columns than reported.
TEST(StoreCrash, DISABLED_KillAtRandomTimesStress) {
  ScratchDir dir;
  std::mt19937 rng(7);
  int unreadable = 0, short_read = 0, recovered = 0, lost_rows = 0, trials = 200;
  for (int trial = 0; trial < trials; ++trial) {
    const auto path = dir.file("stress.h5");
    const int wait_for = std::uniform_int_distribution<int>(1, 60)(rng);
    const int seen = kill_after_flushes(wait_for, 0, [&](const std::function<void()>& flushed) {
      StoreWriter w(path, {});
      for (std::size_t b = 0;; ++b) {
        const Batch d = batch(b % 8);
        w.append_spacetime_columns(d.time_s, b == 0 ? kBinHeights : std::vector<double>{}, d.vy, d.phi);
        w.flush();
        flushed();
      }
    });
    try {
      const SpacetimeData st = StoreReader(path).read_spacetime();
      const std::size_t flushed = static_cast<std::size_t>(seen) * kColumnsPerBatch;
      if (!st.warning.empty()) ++recovered;
      if (st.times() < flushed) ++short_read, lost_rows += static_cast<int>(flushed - st.times());
    } catch (const StoreError& e) {
      ++unreadable;
      std::printf("trial %d: %s\n", trial, e.what());
    }
  }
  std::printf("%d trials: %d unreadable, %d recovered with a warning, %d with fewer columns than flushed (%d lost)\n",
              trials, unreadable, recovered, short_read, lost_rows);
  EXPECT_EQ(unreadable, 0);
}

// Not a unit test (random kill times; run with --gtest_also_run_disabled_tests): as a run does, the child
// appends spacetime columns, writes frames and replaces the checkpoint, flushing each time; the parent
// kills it anywhere, resumes the store (cut back to its checkpoint, store_cut_back.h), appends to it,
// and checks that it holds the columns its checkpoint counted, bit for bit, then the appended ones.
// Before the cut-back (18 Dec 2026) 1-4 of 120 resumes failed ("cannot truncate /spacetime/vy (HDF5:
// inflate() failed)", "the checkpoint expects 16 frames but /frames/000015 is missing"). docs/store.md.
TEST(StoreCrash, DISABLED_KillThenResumeStress) {
  ScratchDir dir;
  std::mt19937 rng(11);
  int failed_resume = 0, failed_read = 0, trials = 120;
  for (int trial = 0; trial < trials; ++trial) {
    const auto path = dir.file("stress.h5");
    std::filesystem::remove(path);
    const int wait_for = std::uniform_int_distribution<int>(2, 40)(rng);
    const int delay_us = std::uniform_int_distribution<int>(0, 3000)(rng);
    const int seen = kill_after_flushes(wait_for, delay_us, [&](const std::function<void()>& flushed) {
      StoreWriter w(path, {});
      for (std::size_t b = 0;; ++b) {
        const Batch d = batch(b % 8);
        w.append_spacetime_columns(d.time_s, b == 0 ? kBinHeights : std::vector<double>{}, d.vy, d.phi);
        if (b % 2 == 0) (void)w.write_frame(test::make_snapshot(500, b));
        if (b % 3 == 0) w.write_checkpoint(test::make_checkpoint(500 + b % 7, 900, 4, b));
        w.flush();
        flushed();
      }
    });
    // SILO_STRESS_KEEP_DIR=D keeps a copy of each killed file whose resume fails, as D/trial_N.h5.
    const char* keep_dir = std::getenv("SILO_STRESS_KEEP_DIR");
    const auto killed_copy = dir.file("killed.h5");
    if (keep_dir) std::filesystem::copy_file(path, killed_copy, std::filesystem::copy_options::overwrite_existing);
    auto keep = [&] {
      if (keep_dir)
        std::filesystem::copy_file(killed_copy, std::filesystem::path(keep_dir) / ("trial_" + std::to_string(trial) + ".h5"),
                                   std::filesystem::copy_options::overwrite_existing);
    };
    try {
      StoreWriter w = StoreWriter::resume(path, {});
      for (std::size_t b = 0; b < 3; ++b) {
        const Batch d = batch(b);
        w.append_spacetime_columns(d.time_s, {}, d.vy, d.phi);
        w.flush();
      }
      w.close();
    } catch (const StoreError& e) {
      ++failed_resume;
      keep();
      std::printf("trial %d (killed after %d flushes): resume: %s\n", trial, seen, e.what());
      continue;
    }
    try {
      // The resumed file holds the batches its checkpoint counted, bitwise, then the three appended.
      const StoreReader reader(path);
      const std::vector<Attribute> cp = reader.read_checkpoint_attributes();
      const std::int64_t counted = std::get<std::int64_t>(*find_attribute(cp, "spacetime_columns"));
      std::vector<double> expected;
      auto add = [&](std::size_t b) {
        const Batch d = batch(b);
        expected.insert(expected.end(), d.time_s.begin(), d.time_s.end());
      };
      for (std::int64_t b = 0; b < counted / static_cast<std::int64_t>(kColumnsPerBatch); ++b)
        add(static_cast<std::size_t>(b) % 8);
      for (std::size_t b = 0; b < 3; ++b) add(b);
      const SpacetimeData st = reader.read_spacetime();
      if (!st.warning.empty() || !bitwise_equal(st.time_s, expected)) {
        ++failed_read;
        keep();
        std::printf("trial %d: after the resume the spacetime holds %zu columns, expected %zu %s\n", trial,
                    st.times(), expected.size(), st.warning.c_str());
      }
    } catch (const StoreError& e) {
      ++failed_read;
      std::printf("trial %d: read after resume: %s\n", trial, e.what());
    }
  }
  std::printf("%d trials: %d could not be resumed, %d unreadable after the resume\n", trials, failed_resume, failed_read);
  EXPECT_EQ(failed_resume + failed_read, 0);
}

}  // namespace
}  // namespace silo::store
