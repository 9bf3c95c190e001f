// run.h5 explains itself to Python users (issue 14): every dataset carries `units` and `description`,
// the spacetime and discharge axes are HDF5 dimension scales that stay attached through appends and
// resume, lists are float64 arrays, and the /waves names are summary.json's (older names still read).
#include <gtest/gtest.h>
#include <hdf5.h>
#include <hdf5_hl.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "app/store/attribute.h"
#include "app/store/layout.h"
#include "app/store/store_reader.h"
#include "app/store/store_writer.h"
#include "store_test_util.h"

namespace silo::store {
namespace {

using test::ScratchDir;

// A fixed-length string attribute of an object (how units and descriptions are written), or "<absent>".
std::string string_attribute(hid_t object, const char* name) {
  if (H5Aexists(object, name) <= 0) return "<absent>";
  hid_t a = H5Aopen(object, name, H5P_DEFAULT);
  hid_t type = H5Aget_type(a);
  std::string out = "<not a fixed-length string>";
  if (H5Tget_class(type) == H5T_STRING && H5Tis_variable_str(type) == 0) {
    std::string text(H5Tget_size(type), '\0');
    H5Aread(a, type, text.data());
    out = text.substr(0, text.find('\0'));
  }
  H5Tclose(type);
  H5Aclose(a);
  return out;
}

herr_t collect_dataset(hid_t, const char* name, const H5O_info_t* info, void* out) {
  if (info->type == H5O_TYPE_DATASET) static_cast<std::vector<std::string>*>(out)->push_back(std::string("/") + name);
  return 0;
}

// Every dataset below the root, by path.
std::vector<std::string> all_datasets(hid_t file) {
  std::vector<std::string> out;
  H5Ovisit(file, H5_INDEX_NAME, H5_ITER_INC, collect_dataset, &out);
  return out;
}

// A file with every kind of dataset the writer makes: spacetime with phi, exits, a frame with live
// fronts, both wave groups and a checkpoint.
void write_full_file(const std::filesystem::path& p) {
  StoreWriter w(p, {{"name", std::string("tiny")}});
  w.append_spacetime_columns(std::vector<double>{0.0, 0.1}, std::vector<double>{0.5, 1.5, 2.5},
                             std::vector<double>(6, -0.2), std::vector<double>(6, 0.6));
  w.append_exits(std::vector<std::int32_t>{7, 3}, std::vector<double>{0.05, 0.09});
  const std::vector<WaveFrontRecord> fronts = {{1, 0.5, 10.0, 120.0, 3.5, 0.9, 58.0, 0.02, 1, 40, 0}};
  w.write_frame(test::make_snapshot(5, 1), fronts);
  w.write_waves(fronts, WaveSummaryRecord{});
  w.write_waves({}, WaveSummaryRecord{}, layout::kWavesStatic);
  w.write_checkpoint(test::make_checkpoint(5, 2, 2, 3));
}

// Every dataset has a `units` and a non-empty `description` string; the units follow docs/store.md's
// rule (SI, "1" for dimensionless, "" for identifiers).
TEST(StoreSelfDescribing, EveryDatasetHasUnitsAndDescription) {
  ScratchDir dir;
  write_full_file(dir.file("run.h5"));
  hid_t f = H5Fopen(dir.file("run.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  const std::vector<std::string> datasets = all_datasets(f);
  EXPECT_GE(datasets.size(), 60u);  // 4 spacetime + 3 discharge + 8 + 11 per frame + 2 x 11 fronts + 22 checkpoint
  std::map<std::string, std::string> units;
  for (const std::string& d : datasets) {
    hid_t ds = H5Dopen2(f, d.c_str(), H5P_DEFAULT);
    units[d] = string_attribute(ds, "units");
    EXPECT_NE(units[d], "<absent>") << d;
    const std::string description = string_attribute(ds, "description");
    EXPECT_NE(description, "<absent>") << d;
    EXPECT_FALSE(description.empty()) << d;
    H5Dclose(ds);
  }
  H5Fclose(f);
  EXPECT_EQ(units["/spacetime/vy"], "m/s");
  EXPECT_EQ(units["/spacetime/phi"], "1");
  EXPECT_EQ(units["/spacetime/time"], "s");
  EXPECT_EQ(units["/spacetime/height"], "m");
  EXPECT_EQ(units["/discharge/time"], "s");
  EXPECT_EQ(units["/discharge/count"], "1");
  EXPECT_EQ(units["/discharge/tag"], "");
  EXPECT_EQ(units["/frames/000000/x"], "m");
  EXPECT_EQ(units["/frames/000000/vy"], "m/s");
  EXPECT_EQ(units["/frames/000000/tag"], "");
  EXPECT_EQ(units["/frames/000000/live_fronts/end_time_s"], "s");
  EXPECT_EQ(units["/waves/fronts/death_height_m"], "m");
  EXPECT_EQ(units["/waves_static/fronts/speed_err_m_per_s"], "m/s");
  EXPECT_EQ(units["/checkpoint/wx"], "rad/s");
  EXPECT_EQ(units["/checkpoint/tz"], "N m");
}

// Checks that `dataset`'s dimension `dim` has exactly one scale attached, and that it is `scale`.
void expect_one_scale(hid_t f, const char* dataset, const char* scale, unsigned dim) {
  hid_t d = H5Dopen2(f, dataset, H5P_DEFAULT), s = H5Dopen2(f, scale, H5P_DEFAULT);
  ASSERT_GE(d, 0) << dataset;
  ASSERT_GE(s, 0) << scale;
  EXPECT_EQ(H5DSis_scale(s), 1) << scale;
  EXPECT_EQ(H5DSis_attached(d, s, dim), 1) << scale << " on dim " << dim << " of " << dataset;
  EXPECT_EQ(H5DSget_num_scales(d, dim), 1) << dataset << " dim " << dim;
  H5Dclose(s);
  H5Dclose(d);
}

// The scales of a file after its first flush, after more appends, and after resume cut it back and
// appended again: attached once each, never twice, and the axes as long as the data they label.
TEST(StoreSelfDescribing, DimensionScalesStayAttachedThroughAppendAndResume) {
  ScratchDir dir;
  const auto p = dir.file("run.h5");
  const std::vector<double> heights = {0.5, 1.5};
  auto check_file = [&](hsize_t expected_rows, hsize_t expected_exits) {
    hid_t f = H5Fopen(p.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    for (const char* field : {layout::kSpacetimeVy, layout::kSpacetimePhi}) {
      expect_one_scale(f, field, layout::kSpacetimeTime, 0);
      expect_one_scale(f, field, layout::kSpacetimeHeight, 1);
      hid_t d = H5Dopen2(f, field, H5P_DEFAULT);
      hid_t space = H5Dget_space(d);
      hsize_t dims[2];
      H5Sget_simple_extent_dims(space, dims, nullptr);
      EXPECT_EQ(dims[0], expected_rows) << field;
      H5Sclose(space);
      H5Dclose(d);
    }
    expect_one_scale(f, layout::kDischargeCount, layout::kDischargeTime, 0);
    expect_one_scale(f, layout::kDischargeTag, layout::kDischargeTime, 0);
    expect_one_scale(f, "/frames/000000/x", "/frames/000000/tag", 0);
    expect_one_scale(f, "/frames/000000/radius", "/frames/000000/tag", 0);
    char name[64];
    hid_t t = H5Dopen2(f, layout::kSpacetimeTime, H5P_DEFAULT);
    ASSERT_GT(H5DSget_scale_name(t, name, sizeof name), 0);
    EXPECT_STREQ(name, "time");  // netCDF readers want the scale's NAME to be the dataset's name
    hid_t space = H5Dget_space(t);
    EXPECT_EQ(H5Sget_simple_extent_npoints(space), static_cast<hssize_t>(expected_rows));
    H5Sclose(space);
    H5Dclose(t);
    hid_t e = H5Dopen2(f, layout::kDischargeTime, H5P_DEFAULT);
    space = H5Dget_space(e);
    EXPECT_EQ(H5Sget_simple_extent_npoints(space), static_cast<hssize_t>(expected_exits));
    H5Sclose(space);
    H5Dclose(e);
    H5Fclose(f);
  };
  auto append = [&](StoreWriter& w, double t0, std::size_t n) {
    std::vector<double> t;
    for (std::size_t k = 0; k < n; ++k) t.push_back(t0 + 0.1 * static_cast<double>(k));
    w.append_spacetime_columns(t, heights, std::vector<double>(2 * n, 1.0), std::vector<double>(2 * n, 0.5));
    w.append_exits(std::vector<std::int32_t>(n, 1), t);
  };
  {
    StoreWriter w(p, {});
    append(w, 0.0, 3);
    w.write_frame(test::make_snapshot(4, 1));
    w.write_checkpoint(test::make_checkpoint(4, 0, 3, 2));
    w.flush();
    ASSERT_NO_FATAL_FAILURE(check_file(3, 3));
    append(w, 0.3, 5);  // after the checkpoint: resume will cut these off
  }
  ASSERT_NO_FATAL_FAILURE(check_file(8, 8));
  {
    StoreWriter w = StoreWriter::resume(p);
    w.close();
  }
  ASSERT_NO_FATAL_FAILURE(check_file(3, 3));
  {
    StoreWriter w = StoreWriter::resume(p);
    append(w, 0.3, 2);
  }
  ASSERT_NO_FATAL_FAILURE(check_file(5, 5));
  EXPECT_EQ(StoreReader(p).read_spacetime().times(), 5u);
}

// Lists are 1-D float64 attributes and round trip exactly, empty and one-element ones included (only a
// scalar dataspace reads back as a scalar).
TEST(StoreSelfDescribing, ListAttributesRoundTrip) {
  ScratchDir dir;
  const std::vector<Attribute> scene = {{"render.zoom_m", std::vector<double>{}},
                                        {"one", std::vector<double>{0.3}},
                                        {"output.frame_times_s", std::vector<double>{0.1, 2.0 / 3.0, -0.0}},
                                        {"scalar", 0.3}};
  { StoreWriter w(dir.file("run.h5"), scene); }
  StoreReader r(dir.file("run.h5"));
  std::map<std::string, AttributeValue> back;
  for (const Attribute& a : r.read_scene_attributes()) back[a.key] = a.value;
  ASSERT_EQ(back.size(), scene.size());
  for (const Attribute& a : scene) EXPECT_EQ(back.at(a.key), a.value) << a.key;
  EXPECT_TRUE(std::signbit(std::get<std::vector<double>>(back.at("output.frame_times_s"))[2]));
  EXPECT_EQ(r.format(), "silo-run-2");
  EXPECT_FALSE(r.scene_text_is_quoted());
}

// The writer names /waves as summary.json does (front_speed_err_m_per_s; fronts' death_time_s), and the
// reader gives those names for a file written before (front_speed_m_per_s_err; end_time_s).
TEST(StoreSelfDescribing, WaveNamesAreSummaryJsonsAndOldNamesStillRead) {
  ScratchDir dir;
  const std::vector<WaveFrontRecord> fronts = {{4, 0.5, 10.0, 120.0, 3.5, 0.9, 58.0, 0.02, 1, 40, 0}};
  WaveSummaryRecord summary;
  summary.extra = {{"front_speed_m_per_s", 1.0}, {"front_speed_err_m_per_s", 0.25}};
  { StoreWriter(dir.file("new.h5"), {}).write_waves(fronts, summary); }
  {
    hid_t f = H5Fopen(dir.file("new.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    hid_t g = H5Gopen2(f, "/waves", H5P_DEFAULT);
    EXPECT_EQ(H5Aexists(g, "front_speed_err_m_per_s"), 1);
    EXPECT_EQ(H5Lexists(f, "/waves/fronts/death_time_s", H5P_DEFAULT), 1);
    EXPECT_EQ(H5Lexists(f, "/waves/fronts/end_time_s", H5P_DEFAULT), 0);
    H5Gclose(g);
    H5Fclose(f);
  }
  // An old file: the same data, renamed the way the writer named it before issue 14.
  {
    StoreWriter w(dir.file("old.h5"), {});
    WaveSummaryRecord old = summary;
    old.extra = {{"front_speed_m_per_s", 1.0}, {"front_speed_m_per_s_err", 0.25}, {"spectral_frequency_hz_err", 0.5},
                 {"spacing_wavelength_m_err", 0.125}};
    w.write_waves(fronts, old);
  }
  {
    hid_t f = H5Fopen(dir.file("old.h5").c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(H5Lmove(f, "/waves/fronts/death_time_s", f, "/waves/fronts/end_time_s", H5P_DEFAULT, H5P_DEFAULT), 0);
    ASSERT_GE(H5Lmove(f, "/waves/fronts/death_height_m", f, "/waves/fronts/end_height_m", H5P_DEFAULT, H5P_DEFAULT), 0);
    H5Fclose(f);
  }
  for (const char* file : {"new.h5", "old.h5"}) {
    const std::optional<WavesRecord> w = StoreReader(dir.file(file)).read_waves();
    ASSERT_TRUE(w.has_value()) << file;
    EXPECT_EQ(w->fronts, fronts) << file;
    const AttributeValue* err = find_attribute(w->summary.extra, "front_speed_err_m_per_s");
    ASSERT_NE(err, nullptr) << file;
    EXPECT_EQ(*err, AttributeValue(0.25)) << file;
    EXPECT_EQ(find_attribute(w->summary.extra, "front_speed_m_per_s_err"), nullptr) << file;
  }
  const std::optional<WavesRecord> old = StoreReader(dir.file("old.h5")).read_waves();
  EXPECT_NE(find_attribute(old->summary.extra, "spectral_frequency_err_hz"), nullptr);
  EXPECT_NE(find_attribute(old->summary.extra, "spacing_wavelength_err_m"), nullptr);
}

}  // namespace
}  // namespace silo::store
