// cut_back_to_checkpoint (app/store/store_cut_back.h): what a kill inside a flush can leave, made by
// hand in a copy of a file taken between flushes (what SIGKILL leaves on disk then), and what a
// resume makes of it. The random-kill version is StoreCrash.DISABLED_KillThenResumeStress.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "app/store/layout.h"
#include "app/store/store_cut_back.h"
#include "app/store/store_error.h"
#include "app/store/store_reader.h"
#include "app/store/store_writer.h"
#include "store_test_util.h"

namespace silo::store {
namespace {

using test::awkward_doubles;
using test::bitwise_equal;
using test::ScratchDir;

constexpr std::size_t kHeights = 16;  // 512 rows per 64 KiB chunk of vy

// Columns [first, first + n) of a deterministic spacetime record.
struct Columns {
  std::vector<double> time_s, vy, phi;
};
Columns columns(std::size_t first, std::size_t n) {
  Columns c;
  for (std::size_t k = first; k < first + n; ++k) {
    c.time_s.push_back(0.001 * static_cast<double>(k));
    const std::vector<double> vy = awkward_doubles(kHeights, 100 + k), phi = awkward_doubles(kHeights, 5000 + k);
    c.vy.insert(c.vy.end(), vy.begin(), vy.end());
    c.phi.insert(c.phi.end(), phi.begin(), phi.end());
  }
  return c;
}
const std::vector<double> kBinHeights = awkward_doubles(kHeights, 7);

void append(StoreWriter& w, std::size_t first, std::size_t n) {
  const Columns c = columns(first, n);
  w.append_spacetime_columns(c.time_s, kBinHeights, c.vy, c.phi);
}

// Flip one byte, `offset` bytes into chunk `index` of dataset `path`.
void flip_byte_in_chunk(const std::filesystem::path& file, const char* path, hsize_t index, hsize_t offset) {
  haddr_t address = HADDR_UNDEF;
  {
    hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    hid_t d = H5Dopen2(f, path, H5P_DEFAULT);
    hid_t space = H5Dget_space(d);
    hsize_t chunk_offset[2] = {0, 0}, size = 0;
    unsigned mask = 0;
    H5Dget_chunk_info(d, space, index, chunk_offset, &mask, &address, &size);
    H5Sclose(space);
    H5Dclose(d);
    H5Fclose(f);
  }
  ASSERT_NE(address, HADDR_UNDEF) << path;
  std::fstream raw(file, std::ios::in | std::ios::out | std::ios::binary);
  raw.seekg(static_cast<std::streamoff>(address + offset));
  char b = 0;
  raw.read(&b, 1);
  b = static_cast<char>(b ^ 0x5a);
  raw.seekp(static_cast<std::streamoff>(address + offset));
  raw.write(&b, 1);
}

std::string bytes_of(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

bool mentions(const std::vector<std::string>& notes, const std::string& text) {
  for (const std::string& n : notes)
    if (n.find(text) != std::string::npos) return true;
  return false;
}

// The rewrite of vy's tail chunk was cut (its checksum fails, in rows after the checkpoint): a reader
// and the resume both recover the 30 rows the checkpoint counts, bitwise; the 10 after it are dropped.
TEST(StoreCutBack, ATornTailChunkStillGivesTheRowsTheCheckpointCounts) {
  ScratchDir dir;
  const auto path = dir.file("run.h5"), killed = dir.file("killed.h5");
  StoreWriter w(path, {});
  append(w, 0, 30);
  w.write_checkpoint(test::make_checkpoint(40, 20, 2, 1));
  w.flush();
  append(w, 30, 10);
  w.flush();
  std::filesystem::copy_file(path, killed);
  flip_byte_in_chunk(killed, layout::kSpacetimeVy, 0, 35 * kHeights * 8 + 3);  // row 35, after the checkpoint
  {
    // The chunk fails its checksum; a reader keeps the rows the checkpoint counts, with a warning.
    const SpacetimeData st = StoreReader(killed).read_spacetime();
    EXPECT_EQ(st.times(), 30u);
    EXPECT_NE(st.warning.find("the first 30 rows, which the checkpoint counts, are whole"), std::string::npos) << st.warning;
  }

  const CutBackReport report = cut_back_to_checkpoint(killed);
  EXPECT_EQ(report.checkpoint, layout::kCheckpoint);
  EXPECT_EQ(report.spacetime_columns, 30);
  EXPECT_TRUE(mentions(report.notes, "/spacetime/vy: the chunk holding rows 0-29 failed its checksum")) << report.notes.size();
  const SpacetimeData st = StoreReader(killed).read_spacetime();
  EXPECT_EQ(st.warning, "");
  const Columns expected = columns(0, 30);
  EXPECT_TRUE(bitwise_equal(st.time_s, expected.time_s));
  EXPECT_TRUE(bitwise_equal(st.vy_m_per_s, expected.vy));
  EXPECT_TRUE(bitwise_equal(st.phi, expected.phi));
  EXPECT_TRUE(bitwise_equal(st.height_m, kBinHeights));
}

// The kill cut the replacement of /checkpoint: the previous one is whole and is used, with the state
// and counts it recorded.
TEST(StoreCutBack, AHalfWrittenCheckpointFallsBackToThePreviousOne) {
  ScratchDir dir;
  const auto path = dir.file("run.h5"), killed = dir.file("killed.h5");
  const sim::Checkpoint first = test::make_checkpoint(40, 20, 2, 1), second = test::make_checkpoint(40, 20, 3, 2);
  StoreWriter w(path, {});
  append(w, 0, 10);
  w.write_frame(test::make_snapshot(40, 1));
  w.write_checkpoint(first);
  w.flush();
  append(w, 10, 10);
  w.write_frame(test::make_snapshot(40, 2));
  w.write_checkpoint(second);
  w.flush();
  std::filesystem::copy_file(path, killed);
  flip_byte_in_chunk(killed, "/checkpoint/x", 0, 5);

  const CutBackReport report = cut_back_to_checkpoint(killed);
  EXPECT_EQ(report.checkpoint, layout::kCheckpointPrevious);
  EXPECT_TRUE(mentions(report.notes, "/checkpoint was not whole")) << (report.notes.empty() ? "" : report.notes[0]);
  const StoreReader reader(killed);
  EXPECT_EQ(test::checkpoint_difference(reader.read_checkpoint(), first), "");
  EXPECT_FALSE(reader.has_group(layout::kCheckpointPrevious));
  EXPECT_EQ(reader.read_spacetime().times(), 10u);
  EXPECT_EQ(reader.list_frames().size(), 1u);
}

// The kill lost the link of the newest frame the checkpoint counts: the run goes on after the frames
// left, and the new file's checkpoint counts those, so that the next frame takes the lost one's number.
TEST(StoreCutBack, ALostFrameLinkLeavesTheFramesBeforeIt) {
  ScratchDir dir;
  const auto path = dir.file("run.h5"), killed = dir.file("killed.h5");
  StoreWriter w(path, {});
  append(w, 0, 5);
  for (std::uint64_t k = 0; k < 3; ++k) w.write_frame(test::make_snapshot(40, k));
  w.write_checkpoint(test::make_checkpoint(40, 20, 2, 1));
  w.flush();
  std::filesystem::copy_file(path, killed);
  {
    hid_t f = H5Fopen(killed.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(H5Ldelete(f, "/frames/000002", H5P_DEFAULT), 0);
    H5Fclose(f);
  }
  const CutBackReport report = cut_back_to_checkpoint(killed);
  EXPECT_EQ(report.frames, 2);
  EXPECT_TRUE(mentions(report.notes, "frames 2-2 of the 3 the checkpoint counts were lost"));
  StoreWriter resumed = StoreWriter::reopen(killed);
  EXPECT_EQ(resumed.frames(), 2);
  EXPECT_EQ(resumed.write_frame(test::make_snapshot(40, 9)), 2);
  resumed.close();
  const StoreReader reader(killed);
  ASSERT_EQ(reader.list_frames().size(), 3u);
  EXPECT_EQ(test::snapshot_difference(reader.read_frame(1), test::make_snapshot(40, 1)), "");
  EXPECT_EQ(test::snapshot_difference(reader.read_frame(2), test::make_snapshot(40, 9)), "");
}

// Damage before the checkpoint's last chunk cannot be repaired: the resume is refused, naming the
// dataset, and the file is left exactly as it was (nothing of the run is lost by trying).
TEST(StoreCutBack, DamageBeforeTheLastChunkIsRefusedAndTheFileIsUntouched) {
  ScratchDir dir;
  const auto path = dir.file("run.h5"), killed = dir.file("killed.h5");
  StoreWriter w(path, {});
  append(w, 0, 600);  // chunks of rows 0-511 and 512-599
  w.write_checkpoint(test::make_checkpoint(40, 20, 2, 1));
  w.flush();
  std::filesystem::copy_file(path, killed);
  flip_byte_in_chunk(killed, layout::kSpacetimeVy, 0, 100);
  const std::string before = bytes_of(killed);
  try {
    (void)StoreWriter::resume(killed);
    ADD_FAILURE() << "the resume of a file damaged before its last chunk was accepted";
  } catch (const StoreError& e) {
    EXPECT_NE(std::string(e.what()).find("/spacetime/vy is damaged in its first 512 rows"), std::string::npos) << e.what();
  }
  EXPECT_EQ(bytes_of(killed), before);
  EXPECT_FALSE(std::filesystem::exists(dir.file("killed.h5.cut-back")));
}

// A finished file keeps one checkpoint; an unfinished one keeps the one before it too.
TEST(StoreCutBack, OnlyAnUnfinishedFileKeepsThePreviousCheckpoint) {
  ScratchDir dir;
  const auto path = dir.file("run.h5"), unfinished = dir.file("unfinished.h5");
  {
    StoreWriter w(path, {});
    append(w, 0, 5);
    w.write_checkpoint(test::make_checkpoint(40, 20, 2, 1));
    w.flush();
    w.write_checkpoint(test::make_checkpoint(40, 20, 2, 2));
    w.flush();
    std::filesystem::copy_file(path, unfinished);
  }
  EXPECT_TRUE(StoreReader(unfinished).has_group(layout::kCheckpointPrevious));
  EXPECT_FALSE(StoreReader(path).has_group(layout::kCheckpointPrevious));
  EXPECT_EQ(test::checkpoint_difference(StoreReader(path).read_checkpoint(), test::make_checkpoint(40, 20, 2, 2)), "");
}

}  // namespace
}  // namespace silo::store
