// StoreWriter -> StoreReader round trips: every dataset comes back bit for bit, appends in batches
// concatenate, checkpoints and waves are replaced, and the on-disk layout is the documented one.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "app/store/analysis_bridge.h"
#include "app/store/layout.h"
#include "app/store/store_error.h"
#include "app/store/store_reader.h"
#include "app/store/store_writer.h"
#include "store_test_util.h"

namespace silo::store {
namespace {

using test::awkward_doubles;
using test::bitwise_equal;
using test::ScratchDir;

std::map<std::string, AttributeValue> as_map(const std::vector<Attribute>& attributes) {
  std::map<std::string, AttributeValue> m;
  for (const Attribute& a : attributes) m[a.key] = a.value;
  return m;
}

TEST(StoreRoundTrip, SceneAttributesKeepTypeAndValue) {
  ScratchDir dir;
  const std::vector<Attribute> scene = {
      {"particles.youngs_modulus_pa", 1e5},
      {"particles.poisson_ratio", 2.0 / 7.0},  // not a short decimal: must survive bit for bit
      {"particles.count", std::int64_t{30000}},
      {"protocol.seed", std::numeric_limits<std::int64_t>::min()},
      {"model.dimension", std::string("quasi2d")},
      {"scene.text", std::string("φ = 0.83\n[silo]\nwidth_m = 63.1\n")},  // UTF-8 and newlines
      {"empty", std::string()},
  };
  { StoreWriter w(dir.file("run.h5"), scene); }
  const auto back = as_map(StoreReader(dir.file("run.h5")).read_scene_attributes());
  ASSERT_EQ(back.size(), scene.size());
  for (const Attribute& a : scene) {
    ASSERT_TRUE(back.count(a.key)) << a.key;
    EXPECT_EQ(back.at(a.key), a.value) << a.key;  // variant ==: same alternative and equal value
  }
  EXPECT_TRUE(StoreReader(dir.file("run.h5")).written_by_silo());
}

// Three batches of 5, 1 and 7 columns with H = 4 heights, flushed after the first two only: the
// reader must see the 13 rows concatenated in order, bit for bit (close() flushes the last batch).
TEST(StoreRoundTrip, SpacetimeAppendedInBatchesConcatenates) {
  ScratchDir dir;
  const std::vector<double> heights = {0.5, 1.5, 2.5, 3.5};
  const std::size_t h = heights.size();
  std::vector<double> all_t, all_vy, all_phi;
  {
    StoreWriter w(dir.file("run.h5"), {});
    std::uint64_t seed = 1;
    for (std::size_t n : {5u, 1u, 7u}) {
      const std::vector<double> t = awkward_doubles(n, seed++), vy = awkward_doubles(n * h, seed++),
                                phi = awkward_doubles(n * h, seed++);
      // Heights only on the first call; later calls may repeat them identically.
      w.append_spacetime_columns(t, all_t.empty() ? heights : std::vector<double>{}, vy, phi);
      all_t.insert(all_t.end(), t.begin(), t.end());
      all_vy.insert(all_vy.end(), vy.begin(), vy.end());
      all_phi.insert(all_phi.end(), phi.begin(), phi.end());
      if (n != 7) w.flush();
    }
    EXPECT_EQ(w.spacetime_columns(), 13);
    EXPECT_EQ(w.flushed_spacetime_columns(), 6);
  }
  const SpacetimeData st = StoreReader(dir.file("run.h5")).read_spacetime();
  EXPECT_EQ(st.times(), 13u);
  EXPECT_EQ(st.heights(), h);
  EXPECT_TRUE(bitwise_equal(st.height_m, heights));
  EXPECT_TRUE(bitwise_equal(st.time_s, all_t));
  EXPECT_TRUE(bitwise_equal(st.vy_m_per_s, all_vy));
  EXPECT_TRUE(bitwise_equal(st.phi, all_phi));
}

// The documented layout: vy is [time x height], chunked, Fletcher32 only, unlimited in time only.
TEST(StoreRoundTrip, SpacetimeIsChunkedChecksummedAndExtendible) {
  ScratchDir dir;
  {
    StoreWriter w(dir.file("run.h5"), {});
    const std::vector<double> heights(50, 1.0);
    w.append_spacetime_columns(std::vector<double>(3, 0.0), heights, std::vector<double>(150, 0.25));
  }
  hid_t f = H5Fopen(dir.file("run.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  hid_t d = H5Dopen2(f, layout::kSpacetimeVy, H5P_DEFAULT);
  ASSERT_GE(d, 0);
  hid_t space = H5Dget_space(d);
  hsize_t dims[2], max_dims[2];
  ASSERT_EQ(H5Sget_simple_extent_dims(space, dims, max_dims), 2);
  EXPECT_EQ(dims[0], 3u);
  EXPECT_EQ(dims[1], 50u);
  EXPECT_EQ(max_dims[0], H5S_UNLIMITED);
  EXPECT_EQ(max_dims[1], 50u);
  hid_t dcpl = H5Dget_create_plist(d);
  EXPECT_EQ(H5Pget_layout(dcpl), H5D_CHUNKED);
  hsize_t chunk[2];
  ASSERT_EQ(H5Pget_chunk(dcpl, 2, chunk), 2);
  // Default target 64 KiB: 65536 / (8 bytes x 50 heights) = 163 rows per chunk.
  EXPECT_EQ(chunk[0], 163u);
  EXPECT_EQ(chunk[1], 50u);
  std::vector<H5Z_filter_t> filters;
  for (int i = 0; i < H5Pget_nfilters(dcpl); ++i) {
    unsigned flags = 0;
    size_t n = 0;
    filters.push_back(H5Pget_filter2(dcpl, static_cast<unsigned>(i), &flags, &n, nullptr, 0, nullptr, nullptr));
  }
  // A checksum, and no compression: an uncompressed chunk keeps its place and size when the growing tail
  // is rewritten, so a kill inside a flush cannot lose the rows before it (store_cut_back.h).
  EXPECT_EQ(filters, std::vector<H5Z_filter_t>{H5Z_FILTER_FLETCHER32});
  EXPECT_FALSE(H5Lexists(f, layout::kSpacetimePhi, H5P_DEFAULT) > 0);  // no phi given, none stored
  H5Pclose(dcpl);
  H5Sclose(space);
  H5Dclose(d);
  H5Fclose(f);
  const SpacetimeData st = StoreReader(dir.file("run.h5")).read_spacetime();
  EXPECT_TRUE(st.phi.empty());
  EXPECT_EQ(st.vy(2, 49), 0.25);
}

// float32 storage: the reader returns each value rounded to float, i.e. double(float(v)).
TEST(StoreRoundTrip, Float32SpacetimeRoundsToFloat) {
  ScratchDir dir;
  StoreOptions options;
  options.spacetime_float32 = true;
  const std::vector<double> vy = {0.1, -2.0 / 3.0, 1e-3, 12345.678};
  {
    StoreWriter w(dir.file("run.h5"), {}, options);
    w.append_spacetime_columns(std::vector<double>{0.0, 1.0}, std::vector<double>{1.0, 2.0}, vy);
  }
  const SpacetimeData st = StoreReader(dir.file("run.h5")).read_spacetime();
  ASSERT_EQ(st.vy_m_per_s.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(st.vy_m_per_s[i], static_cast<double>(static_cast<float>(vy[i])));
}

// Exits in two batches (3 then 2): tags and times concatenate; count is the running total 1..5.
TEST(StoreRoundTrip, ExitsAppendAndCount) {
  ScratchDir dir;
  {
    StoreWriter w(dir.file("run.h5"), {});
    w.append_exits(std::vector<std::int32_t>{7, 3, 11}, std::vector<double>{1.0, 1.5, 2.25});
    w.flush();
    w.append_exits(std::vector<std::int32_t>{0, 42}, std::vector<double>{3.0, 0.1 + 0.2});
    EXPECT_EQ(w.exits(), 5);
  }
  const ExitRecords e = StoreReader(dir.file("run.h5")).read_exits();
  EXPECT_EQ(e.tag, (std::vector<std::int32_t>{7, 3, 11, 0, 42}));
  EXPECT_TRUE(bitwise_equal(e.time_s, {1.0, 1.5, 2.25, 3.0, 0.1 + 0.2}));
  EXPECT_EQ(e.count, (std::vector<std::int64_t>{1, 2, 3, 4, 5}));
}

// An unused writer still leaves the documented, empty datasets: /discharge exists with length 0.
TEST(StoreRoundTrip, EmptyRunHasEmptyDischargeAndNoSpacetime) {
  ScratchDir dir;
  { StoreWriter w(dir.file("run.h5"), {{"a", 1.0}}); }
  StoreReader r(dir.file("run.h5"));
  EXPECT_FALSE(r.has_spacetime());
  EXPECT_FALSE(r.has_checkpoint());
  EXPECT_TRUE(r.read_exits().time_s.empty());
  EXPECT_TRUE(r.list_frames().empty());
  EXPECT_FALSE(r.read_waves().has_value());
}

// Frames of 300, 0 and 17 particles (particles leave; an empty silo is legal) come back exactly.
TEST(StoreRoundTrip, FramesRoundTripBitwise) {
  ScratchDir dir;
  std::vector<sim::Snapshot> frames = {test::make_snapshot(300, 1), test::make_snapshot(0, 2),
                                       test::make_snapshot(17, 3)};
  {
    StoreWriter w(dir.file("run.h5"), {});
    EXPECT_EQ(w.write_frame(frames[0]), 0);
    w.flush();
    EXPECT_EQ(w.write_frame(frames[1]), 1);
    EXPECT_EQ(w.write_frame(frames[2]), 2);
  }
  StoreReader r(dir.file("run.h5"));
  const std::vector<FrameInfo> list = r.list_frames();
  ASSERT_EQ(list.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(list[i].index, static_cast<std::int64_t>(i));
    EXPECT_EQ(list[i].time_s, frames[i].time_s);
    EXPECT_EQ(list[i].particles, static_cast<std::int64_t>(frames[i].tag.size()));
    EXPECT_EQ(test::snapshot_difference(r.read_frame(static_cast<std::int64_t>(i)), frames[i]), "") << "frame " << i;
  }
  EXPECT_THROW(r.read_frame(3), StoreError);
}

// Each frame keeps the fronts live at it (both kinds), so that silo render draws the run's marks; a frame
// written with none has an empty table.
TEST(StoreRoundTrip, FramesKeepTheirLiveFronts) {
  ScratchDir dir;
  const std::vector<WaveFrontRecord> live = {{3, 0.5, 10.0, 120.0, 2.0, 0.9, 58.0, 0.0, -1, 0, 0},
                                             {7, 0.2, 30.0, 140.0, 3.0, 0.9, 128.0, 0.0, +1, 0, 1}};
  {
    StoreWriter w(dir.file("run.h5"), {});
    w.write_frame(test::make_snapshot(10, 1), live);
    w.write_frame(test::make_snapshot(10, 2));
  }
  StoreReader r(dir.file("run.h5"));
  const auto f0 = r.read_frame_fronts(0), f1 = r.read_frame_fronts(1);
  ASSERT_TRUE(f0.has_value());
  EXPECT_EQ(*f0, live);
  ASSERT_TRUE(f1.has_value());
  EXPECT_TRUE(f1->empty());
  EXPECT_FALSE(r.read_frame_fronts(2).has_value());
}

// The checkpoint comes back bit for bit, including a uint64 RNG state above INT64_MAX, and a second
// checkpoint replaces the first (with the counts of what had been appended when it was taken).
TEST(StoreRoundTrip, CheckpointRoundTripsAndIsReplaced) {
  ScratchDir dir;
  const sim::Checkpoint first = test::make_checkpoint(40, 90, 5, 1);
  const sim::Checkpoint second = test::make_checkpoint(33, 70, 12, 2);
  {
    StoreWriter w(dir.file("run.h5"), {});
    w.write_checkpoint(first);
    w.flush();
    w.append_spacetime_columns(std::vector<double>{0.0, 1.0}, std::vector<double>{1.0}, std::vector<double>{2.0, 3.0});
    w.write_frame(test::make_snapshot(3, 9));
    w.write_checkpoint(second);
  }
  StoreReader r(dir.file("run.h5"));
  ASSERT_TRUE(r.has_checkpoint());
  EXPECT_EQ(test::checkpoint_difference(r.read_checkpoint(), second), "");
  const auto attrs = as_map(r.read_checkpoint_attributes());
  EXPECT_EQ(attrs.at("spacetime_columns"), AttributeValue(std::int64_t{2}));
  EXPECT_EQ(attrs.at("frames"), AttributeValue(std::int64_t{1}));
  EXPECT_EQ(attrs.at("exits"), AttributeValue(std::int64_t{0}));
}

// A hopper's checkpoint names its seven walls (sim/walls/wall_list.h): run.h5 keeps the names with
// the histories.
TEST(StoreRoundTrip, ACheckpointKeepsTheNamesOfItsWalls) {
  ScratchDir dir;
  sim::Checkpoint c = test::make_checkpoint(12, 4, 1, 3);
  c.wall_ids = {"left", "right", "front", "back", "floor", "hopper_left", "hopper_right"};
  c.wall_history.resize(12 * 7 * 3, 0.25);  // 7 slots x 3 components for 12 particles
  { StoreWriter(dir.file("run.h5"), {}).write_checkpoint(c); }
  EXPECT_EQ(test::checkpoint_difference(StoreReader(dir.file("run.h5")).read_checkpoint(), c), "");
  // (the cache's binary file: HopperWall.AHoppersCheckpointNamesItsWallsAndContinuesBitForBit)
}

TEST(StoreRoundTrip, EmptyCheckpointRoundTrips) {
  ScratchDir dir;
  const sim::Checkpoint empty;
  { StoreWriter(dir.file("run.h5"), {}).write_checkpoint(empty); }
  EXPECT_EQ(test::checkpoint_difference(StoreReader(dir.file("run.h5")).read_checkpoint(), empty), "");
}

// Waves: fronts and summary come back; a second write replaces both (no stale fronts or extras).
TEST(StoreRoundTrip, WavesRoundTripAndAreReplaced) {
  ScratchDir dir;
  const std::vector<WaveFrontRecord> fronts = {{1, 0.5, 10.0, 120.0, 3.5, 0.9, 58.0, 0.02, 1, 40},
                                               {2, 0.7, 12.5, 118.0, 2.0, 1.1, 60.0, 0.03, -1, 35}};
  WaveSummaryRecord summary;
  summary.speed_m_per_s = 119.0;
  summary.speed_err_m_per_s = 1.5;
  summary.frequency_hz = 4.2;
  summary.extra = {{"estimators_agree", std::int64_t{1}}, {"note", std::string("slant stack")}};
  { StoreWriter(dir.file("once.h5"), {}).write_waves(fronts, summary); }
  const std::optional<WavesRecord> once = StoreReader(dir.file("once.h5")).read_waves();
  ASSERT_TRUE(once.has_value());
  EXPECT_EQ(once->fronts, fronts);
  EXPECT_EQ(once->summary.speed_m_per_s, 119.0);
  EXPECT_EQ(once->summary.speed_err_m_per_s, 1.5);
  EXPECT_EQ(once->summary.frequency_hz, 4.2);
  EXPECT_TRUE(std::isnan(once->summary.wavelength_m));  // never measured: NaN, not 0
  EXPECT_EQ(as_map(once->summary.extra), as_map(summary.extra));

  WaveSummaryRecord later;
  later.speed_m_per_s = 99.0;
  {
    StoreWriter w(dir.file("twice.h5"), {});
    w.write_waves(fronts, summary);
    w.flush();
    w.write_waves(std::vector<WaveFrontRecord>{fronts[1]}, later);
  }
  const std::optional<WavesRecord> twice = StoreReader(dir.file("twice.h5")).read_waves();
  ASSERT_TRUE(twice.has_value());
  EXPECT_EQ(twice->fronts, std::vector<WaveFrontRecord>{fronts[1]});
  EXPECT_EQ(twice->summary.speed_m_per_s, 99.0);
  EXPECT_TRUE(std::isnan(twice->summary.frequency_hz));
  EXPECT_TRUE(twice->summary.extra.empty());
}

// Misuse is reported at the call, naming what was expected.
TEST(StoreWriterErrors, AppendChecksSizes) {
  ScratchDir dir;
  StoreWriter w(dir.file("run.h5"), {});
  const std::vector<double> t = {0.0, 1.0}, h = {1.0, 2.0, 3.0};
  try {
    w.append_spacetime_columns(t, h, std::vector<double>(5, 0.0));
    FAIL() << "no throw";
  } catch (const StoreError& e) {
    EXPECT_NE(std::string(e.what()).find("vy has 5 values, expected 2 columns x 3 heights = 6"), std::string::npos)
        << e.what();
  }
  try {
    w.append_spacetime_columns(t, {}, std::vector<double>(6, 0.0));
    FAIL() << "no throw";
  } catch (const StoreError& e) {
    EXPECT_NE(std::string(e.what()).find("first call must give the bin heights"), std::string::npos) << e.what();
  }
  w.append_spacetime_columns(t, h, std::vector<double>(6, 0.0));  // no phi: fixed from now on
  EXPECT_THROW(w.append_spacetime_columns(t, {}, std::vector<double>(6, 0.0), std::vector<double>(6, 0.0)),
               StoreError);
  EXPECT_THROW(w.append_spacetime_columns(t, std::vector<double>{1.0, 2.0, 4.0}, std::vector<double>(6, 0.0)),
               StoreError);
  EXPECT_THROW(w.append_exits(std::vector<std::int32_t>{1, 2}, std::vector<double>{1.0}), StoreError);
  sim::Snapshot bad = test::make_snapshot(4, 1);
  bad.vz.pop_back();
  EXPECT_THROW(w.write_frame(bad), StoreError);
  w.close();
  EXPECT_FALSE(w.is_open());
  EXPECT_THROW(w.append_exits(std::vector<std::int32_t>{1}, std::vector<double>{1.0}), StoreError);
  w.close();  // idempotent
}

// The memory backstop: with auto_flush_bytes = 1000, staging 2 columns x 40 heights (2 x 40 x 8 = 640
// bytes of vy + 16 of time) stays staged; 2 more (1312 bytes) trigger a flush, leaving nothing staged.
TEST(StoreWriter, FlushesByItselfWhenTooMuchIsStaged) {
  ScratchDir dir;
  StoreOptions options;
  options.auto_flush_bytes = 1000;
  StoreWriter w(dir.file("run.h5"), {}, options);
  const std::vector<double> heights(40, 1.0), t(2, 0.0), vy(80, 0.5);
  w.append_spacetime_columns(t, heights, vy);
  EXPECT_EQ(w.flushed_spacetime_columns(), 0);
  EXPECT_EQ(w.staged_bytes(), 656u);
  w.append_spacetime_columns(t, {}, vy);
  EXPECT_EQ(w.flushed_spacetime_columns(), 4);
  EXPECT_EQ(w.staged_bytes(), 0u);
}

TEST(StoreWriterErrors, RefusesToOverwriteWhenAskedAndNamesBadDirectory) {
  ScratchDir dir;
  { StoreWriter w(dir.file("run.h5"), {}); }
  StoreOptions keep;
  keep.overwrite = false;
  EXPECT_THROW(StoreWriter(dir.file("run.h5"), {}, keep), StoreError);
  try {
    StoreWriter w(dir.file("no/such/dir/run.h5"), {});
    FAIL() << "no throw";
  } catch (const StoreError& e) {
    EXPECT_NE(std::string(e.what()).find("no/such/dir/run.h5"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace silo::store

namespace silo::store {
namespace {

// Resume: a run appends 3 + 2 columns, 2 exits, 2 frames, takes a checkpoint, then appends 4 columns,
// 1 exit and 1 frame more. Resuming cuts back to the checkpoint (5 columns, 2 exits, 2 frames);
// appending 1 column, 1 exit and 1 frame then gives 6 columns (the first 5 and the new one),
// exits [tags 10, 11, 30] with count 1, 2, 3, and frames 0, 1 and the new frame as index 2.
TEST(StoreResume, CutsBackToTheCheckpointAndContinues) {
  ScratchDir dir;
  const auto path = dir.file("run.h5");
  const std::vector<double> heights = {1.0, 2.0};
  std::vector<double> kept_t, kept_vy;
  const sim::Checkpoint cp = test::make_checkpoint(5, 4, 2, 3);
  {
    StoreWriter w(path, {{"particles.count", std::int64_t{5}}});
    for (std::size_t n : {3u, 2u}) {
      const auto t = awkward_doubles(n, 10 + n), vy = awkward_doubles(2 * n, 20 + n);
      w.append_spacetime_columns(t, heights, vy);
      kept_t.insert(kept_t.end(), t.begin(), t.end());
      kept_vy.insert(kept_vy.end(), vy.begin(), vy.end());
    }
    w.append_exits(std::vector<std::int32_t>{10, 11}, std::vector<double>{0.1, 0.2});
    w.write_frame(test::make_snapshot(4, 1));
    w.write_frame(test::make_snapshot(4, 2));
    w.write_checkpoint(cp);
    w.flush();
    w.append_spacetime_columns(awkward_doubles(4, 7), {}, awkward_doubles(8, 8));
    w.append_exits(std::vector<std::int32_t>{20}, std::vector<double>{0.3});
    w.write_frame(test::make_snapshot(4, 3));
  }
  const auto new_t = awkward_doubles(1, 40), new_vy = awkward_doubles(2, 41);
  {
    StoreWriter w = StoreWriter::resume(path);
    EXPECT_EQ(w.spacetime_columns(), 5);
    EXPECT_EQ(w.exits(), 2);
    EXPECT_EQ(w.frames(), 2);
    w.append_spacetime_columns(new_t, heights, new_vy);  // heights may be repeated, identical
    w.append_exits(std::vector<std::int32_t>{30}, std::vector<double>{0.5});
    EXPECT_EQ(w.write_frame(test::make_snapshot(4, 4)), 2);
  }
  StoreReader r(path);
  const SpacetimeData st = r.read_spacetime();
  kept_t.insert(kept_t.end(), new_t.begin(), new_t.end());
  kept_vy.insert(kept_vy.end(), new_vy.begin(), new_vy.end());
  EXPECT_TRUE(bitwise_equal(st.time_s, kept_t));
  EXPECT_TRUE(bitwise_equal(st.vy_m_per_s, kept_vy));
  const ExitRecords e = r.read_exits();
  EXPECT_EQ(e.tag, (std::vector<std::int32_t>{10, 11, 30}));
  EXPECT_EQ(e.count, (std::vector<std::int64_t>{1, 2, 3}));
  const std::vector<FrameInfo> frames = r.list_frames();
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(test::snapshot_difference(r.read_frame(2), test::make_snapshot(4, 4)), "");
  EXPECT_EQ(test::checkpoint_difference(r.read_checkpoint(), cp), "");
  EXPECT_EQ(r.read_scene_attributes().size(), 1u);
}

TEST(StoreResume, NeedsACheckpoint) {
  ScratchDir dir;
  { StoreWriter w(dir.file("run.h5"), {}); }
  try {
    StoreWriter::resume(dir.file("run.h5"));
    FAIL() << "no throw";
  } catch (const StoreError& e) {
    EXPECT_NE(std::string(e.what()).find("has no /checkpoint"), std::string::npos) << e.what();
  }
  EXPECT_THROW(StoreWriter::resume(dir.file("missing.h5")), StoreError);
}

}  // namespace
}  // namespace silo::store


namespace silo::store {
namespace {

// analysis::Column batches go in, analysis::SpacetimeField comes out: the same numbers.
TEST(StoreBridge, AnalysisColumnsRoundTrip) {
  ScratchDir dir;
  const std::vector<double> heights = {0.5, 1.5, 2.5};
  std::vector<analysis::Column> cols(4);
  for (std::size_t k = 0; k < cols.size(); ++k) {
    cols[k].time_s = 0.01 * static_cast<double>(k);
    cols[k].vy_m_per_s = awkward_doubles(3, 50 + k);
    cols[k].phi = awkward_doubles(3, 60 + k);
  }
  struct Exit {
    std::int32_t tag;
    double time_s;
  };
  {
    StoreWriter w(dir.file("run.h5"), {});
    append_columns(w, heights, {cols.begin(), cols.begin() + 1});
    append_columns(w, heights, {cols.begin() + 1, cols.end()});
    append_exit_records(w, std::vector<Exit>{{4, 0.5}, {9, 0.75}});
  }
  StoreReader r(dir.file("run.h5"));
  const analysis::SpacetimeField f = to_field(r.read_spacetime());
  ASSERT_EQ(f.n_times(), 4u);
  ASSERT_EQ(f.n_heights(), 3u);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(f.time_s[k], cols[k].time_s);
    EXPECT_TRUE(bitwise_equal({f.vy_m_per_s.begin() + 3 * k, f.vy_m_per_s.begin() + 3 * k + 3}, cols[k].vy_m_per_s));
    EXPECT_TRUE(bitwise_equal({f.phi.begin() + 3 * k, f.phi.begin() + 3 * k + 3}, cols[k].phi));
  }
  EXPECT_EQ(r.read_exits().tag, (std::vector<std::int32_t>{4, 9}));
}

// A WaveReport maps onto /waves: the run's numbers, the fronts, and the other estimators as extras.
TEST(StoreBridge, WaveReportMapsToWaves) {
  ScratchDir dir;
  analysis::WaveReport report;
  report.speed_m_per_s = analysis::Measured::of(31.0, 0.5);
  report.frequency_hz = analysis::Measured::of(0.5, 0.02);
  report.wavelength_m = analysis::Measured::unresolved("no frequency");
  report.n_fronts = 1;
  analysis::Front front;
  front.id = 7;
  front.polarity = -1;
  front.birth_time_s = 1.0;
  front.death_time_s = 2.0;
  front.speed_m_per_s = 30.5;
  front.n_points = 12;
  report.fronts.push_back(front);
  const auto [fronts, summary] = wave_records(report);
  { StoreWriter(dir.file("run.h5"), {}).write_waves(fronts, summary); }
  const std::optional<WavesRecord> w = StoreReader(dir.file("run.h5")).read_waves();
  ASSERT_TRUE(w.has_value());
  EXPECT_EQ(w->summary.speed_m_per_s, 31.0);
  EXPECT_EQ(w->summary.frequency_err_hz, 0.02);
  EXPECT_TRUE(std::isnan(w->summary.wavelength_m));
  ASSERT_EQ(w->fronts.size(), 1u);
  EXPECT_EQ(w->fronts[0].id, 7);
  EXPECT_EQ(w->fronts[0].polarity, -1);
  EXPECT_EQ(w->fronts[0].end_time_s, 2.0);
  EXPECT_EQ(w->fronts[0].n_points, 12);
  EXPECT_EQ(*find_attribute(w->summary.extra, "n_fronts"), AttributeValue(std::int64_t{1}));
}

}  // namespace
}  // namespace silo::store
