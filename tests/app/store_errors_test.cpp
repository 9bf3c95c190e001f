// StoreReader on files it did not write: foreign HDF5 files with just the spacetime datasets are
// readable; missing files, non-HDF5 files and wrong shapes give StoreError naming file, dataset, expectation.
// Foreign files are made here with the raw HDF5 C API, the way another tool (h5py, a Fortran code) would.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <fstream>
#include <string>
#include <vector>

#include "app/store/store_error.h"
#include "app/store/store_reader.h"
#include "store_test_util.h"

namespace silo::store {
namespace {

using test::ScratchDir;

// A minimal foreign-file builder over the C API (no silo code involved).
class ForeignFile {
 public:
  explicit ForeignFile(const std::filesystem::path& p) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    file_ = H5Fcreate(p.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    EXPECT_GE(file_, 0);
  }
  ~ForeignFile() { H5Fclose(file_); }
  void group(const char* path) { H5Gclose(H5Gcreate2(file_, path, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT)); }
  // A dataset of the given shape and file type, written from doubles (HDF5 converts).
  void dataset(const char* path, std::vector<hsize_t> dims, hid_t file_type, const std::vector<double>& values,
               bool chunked = false) {
    hid_t space = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
    hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
    if (chunked) {
      H5Pset_chunk(dcpl, static_cast<int>(dims.size()), dims.data());
      H5Pset_deflate(dcpl, 6);
    }
    hid_t d = H5Dcreate2(file_, path, file_type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
    ASSERT_GE(d, 0) << path;
    if (!values.empty()) H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
    H5Dclose(d);
    H5Pclose(dcpl);
    H5Sclose(space);
  }
  // A fixed-length string dataset (not numbers).
  void strings(const char* path, hsize_t n) {
    hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, 8);
    hid_t space = H5Screate_simple(1, &n, nullptr);
    H5Dclose(H5Dcreate2(file_, path, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
    H5Sclose(space);
    H5Tclose(type);
  }

 private:
  hid_t file_ = -1;
};

// Expect `f` to throw StoreError whose message contains every fragment.
template <class F>
void expect_store_error(F f, const std::vector<std::string>& fragments) {
  try {
    f();
    ADD_FAILURE() << "expected StoreError";
  } catch (const StoreError& e) {
    const std::string what = e.what();
    for (const std::string& fragment : fragments)
      EXPECT_NE(what.find(fragment), std::string::npos) << "message: " << what << "\nlacks: " << fragment;
  }
}

// A foreign file with only the three spacetime datasets, in other types and layouts than ours
// (vy float32 chunked+deflate, time int32 contiguous, height float64): readable, values converted.
TEST(StoreForeign, OnlyTheThreeSpacetimeDatasetsIsReadable) {
  ScratchDir dir;
  const auto p = dir.file("foreign.h5");
  {
    ForeignFile f(p);
    f.group("/spacetime");
    // vy values chosen to be exact in float32, so the comparison below can be exact.
    f.dataset("/spacetime/vy", {3, 2}, H5T_IEEE_F32LE, {0.5, -1.25, 2.0, 0.0, -0.125, 1024.0}, true);
    f.dataset("/spacetime/time", {3}, H5T_STD_I32LE, {0, 1, 2});
    f.dataset("/spacetime/height", {2}, H5T_IEEE_F64BE, {0.1, 0.2});  // big-endian, converted by HDF5
  }
  StoreReader r(p);
  EXPECT_FALSE(r.written_by_silo());
  EXPECT_TRUE(r.has_spacetime());
  const SpacetimeData st = r.read_spacetime();
  EXPECT_EQ(st.time_s, (std::vector<double>{0, 1, 2}));
  EXPECT_EQ(st.height_m, (std::vector<double>{0.1, 0.2}));
  EXPECT_EQ(st.vy_m_per_s, (std::vector<double>{0.5, -1.25, 2.0, 0.0, -0.125, 1024.0}));
  EXPECT_EQ(st.vy(2, 1), 1024.0);  // row-major [time][height]
  EXPECT_TRUE(st.phi.empty());
  // Everything else is simply absent, not an error.
  EXPECT_TRUE(r.read_scene_attributes().empty());
  EXPECT_TRUE(r.read_exits().time_s.empty());
  EXPECT_TRUE(r.list_frames().empty());
  EXPECT_FALSE(r.has_checkpoint());
  EXPECT_FALSE(r.read_waves().has_value());
}

TEST(StoreErrors, MissingFile) {
  ScratchDir dir;
  const auto p = dir.file("nothing_here.h5");
  expect_store_error([&] { StoreReader r(p); }, {"cannot open '" + p.string() + "'", "no such file"});
}

TEST(StoreErrors, DirectoryIsNotAFile) {
  ScratchDir dir;
  const auto p = dir.file("run.h5");
  std::filesystem::create_directory(p);
  expect_store_error([&] { StoreReader r(p); }, {p.string(), "is a directory"});
}

TEST(StoreErrors, TextFileRenamedH5IsNotHdf5) {
  ScratchDir dir;
  const auto p = dir.file("notes.h5");
  std::ofstream(p) << "this is a text file, not HDF5\n";
  expect_store_error([&] { StoreReader r(p); }, {"cannot open '" + p.string() + "'", "not an HDF5 file"});
}

TEST(StoreErrors, ForeignHdf5WithoutTheDatasets) {
  ScratchDir dir;
  const auto p = dir.file("other.h5");
  {
    ForeignFile f(p);
    f.dataset("/temperature", {4}, H5T_IEEE_F64LE, {1, 2, 3, 4});
  }
  StoreReader r(p);
  EXPECT_FALSE(r.has_spacetime());
  expect_store_error([&] { r.read_spacetime(); },
                     {p.string() + "' has no dataset '/spacetime/vy'", "expected a [time x height] array"});
  expect_store_error([&] { r.read_checkpoint(); }, {p.string(), "has no group '/checkpoint'"});
  expect_store_error([&] { r.read_frame(0); }, {p.string(), "has no frame 0"});
}

TEST(StoreErrors, MissingTimeDataset) {
  ScratchDir dir;
  const auto p = dir.file("f.h5");
  {
    ForeignFile f(p);
    f.group("/spacetime");
    f.dataset("/spacetime/vy", {2, 2}, H5T_IEEE_F64LE, {1, 2, 3, 4});
    f.dataset("/spacetime/height", {2}, H5T_IEEE_F64LE, {1, 2});
  }
  expect_store_error([&] { StoreReader(p).read_spacetime(); }, {"has no dataset '/spacetime/time'"});
}

TEST(StoreErrors, WrongRank) {
  ScratchDir dir;
  const auto p = dir.file("f.h5");
  {
    ForeignFile f(p);
    f.group("/spacetime");
    f.dataset("/spacetime/vy", {6}, H5T_IEEE_F64LE, {1, 2, 3, 4, 5, 6});
    f.dataset("/spacetime/time", {6}, H5T_IEEE_F64LE, {1, 2, 3, 4, 5, 6});
    f.dataset("/spacetime/height", {1}, H5T_IEEE_F64LE, {1});
  }
  expect_store_error([&] { StoreReader(p).read_spacetime(); },
                     {p.string(), "dataset '/spacetime/vy' has shape [6], expected rank 2", "[time x height]"});
}

// vy is [3 x 2], so time needs 3 values and height 2; the message says which and why.
TEST(StoreErrors, TimeAndHeightLengthsMustMatchVy) {
  ScratchDir dir;
  const auto bad_time = dir.file("t.h5"), bad_height = dir.file("h.h5");
  {
    ForeignFile f(bad_time);
    f.group("/spacetime");
    f.dataset("/spacetime/vy", {3, 2}, H5T_IEEE_F64LE, {1, 2, 3, 4, 5, 6});
    f.dataset("/spacetime/time", {4}, H5T_IEEE_F64LE, {1, 2, 3, 4});
    f.dataset("/spacetime/height", {2}, H5T_IEEE_F64LE, {1, 2});
  }
  {
    ForeignFile f(bad_height);
    f.group("/spacetime");
    f.dataset("/spacetime/vy", {3, 2}, H5T_IEEE_F64LE, {1, 2, 3, 4, 5, 6});
    f.dataset("/spacetime/time", {3}, H5T_IEEE_F64LE, {1, 2, 3});
    f.dataset("/spacetime/height", {3}, H5T_IEEE_F64LE, {1, 2, 3});
  }
  expect_store_error([&] { StoreReader(bad_time).read_spacetime(); },
                     {"'/spacetime/time' has 4 values, expected 3 (one per row of /spacetime/vy [3 x 2])"});
  expect_store_error([&] { StoreReader(bad_height).read_spacetime(); },
                     {"'/spacetime/height' has 3 values, expected 2 (one per column of /spacetime/vy [3 x 2])"});
}

TEST(StoreErrors, PhiMustHaveTheShapeOfVy) {
  ScratchDir dir;
  const auto p = dir.file("f.h5");
  {
    ForeignFile f(p);
    f.group("/spacetime");
    f.dataset("/spacetime/vy", {2, 2}, H5T_IEEE_F64LE, {1, 2, 3, 4});
    f.dataset("/spacetime/phi", {2, 3}, H5T_IEEE_F64LE, {1, 2, 3, 4, 5, 6});
    f.dataset("/spacetime/time", {2}, H5T_IEEE_F64LE, {1, 2});
    f.dataset("/spacetime/height", {2}, H5T_IEEE_F64LE, {1, 2});
  }
  expect_store_error([&] { StoreReader(p).read_spacetime(); },
                     {"'/spacetime/phi' has shape [2 x 3], expected the shape of /spacetime/vy [2 x 2]"});
}

TEST(StoreErrors, NonNumericAndNonDatasetVy) {
  ScratchDir dir;
  const auto text = dir.file("text.h5"), grouped = dir.file("group.h5");
  {
    ForeignFile f(text);
    f.group("/spacetime");
    f.strings("/spacetime/time", 2);
    f.dataset("/spacetime/vy", {2, 1}, H5T_IEEE_F64LE, {1, 2});
    f.dataset("/spacetime/height", {1}, H5T_IEEE_F64LE, {1});
  }
  {
    ForeignFile f(grouped);
    f.group("/spacetime");
    f.group("/spacetime/vy");
  }
  expect_store_error([&] { StoreReader(text).read_spacetime(); },
                     {"dataset '/spacetime/time' does not hold numbers"});
  expect_store_error([&] { StoreReader(grouped).read_spacetime(); }, {"'/spacetime/vy' is not a dataset"});
}

// A foreign /scene with attribute types we do not write (float32, int16, fixed-length string, an array)
// reads the scalars converted and skips the array.
TEST(StoreForeign, SceneAttributesOfOtherTypes) {
  ScratchDir dir;
  const auto p = dir.file("f.h5");
  {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    hid_t f = H5Fcreate(p.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    hid_t g = H5Gcreate2(f, "/scene", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    hid_t scalar = H5Screate(H5S_SCALAR);
    const float gravity = 0.5f;
    hid_t a = H5Acreate2(g, "gravity", H5T_IEEE_F32LE, scalar, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, H5T_NATIVE_FLOAT, &gravity);
    H5Aclose(a);
    const short count = 300;
    a = H5Acreate2(g, "count", H5T_STD_I16BE, scalar, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, H5T_NATIVE_SHORT, &count);
    H5Aclose(a);
    hid_t s = H5Tcopy(H5T_C_S1);
    H5Tset_size(s, 10);
    H5Tset_strpad(s, H5T_STR_SPACEPAD);
    a = H5Acreate2(g, "name", s, scalar, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, s, "hopper    ");
    H5Aclose(a);
    H5Tclose(s);
    const hsize_t three = 3;
    hid_t vec = H5Screate_simple(1, &three, nullptr);
    const double xyz[3] = {1, 2, 3};
    a = H5Acreate2(g, "origin", H5T_IEEE_F64LE, vec, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, H5T_NATIVE_DOUBLE, xyz);
    H5Aclose(a);
    H5Sclose(vec);
    H5Sclose(scalar);
    H5Gclose(g);
    H5Fclose(f);
  }
  const std::vector<Attribute> attrs = StoreReader(p).read_scene_attributes();
  // Sorted by name; "origin" (3 values, a 1-D array) is a list of doubles.
  ASSERT_EQ(attrs.size(), 4u);
  EXPECT_EQ(attrs[0], (Attribute{"count", std::int64_t{300}}));
  EXPECT_EQ(attrs[1], (Attribute{"gravity", 0.5}));
  EXPECT_EQ(attrs[2], (Attribute{"name", std::string("hopper")}));
  EXPECT_EQ(attrs[3], (Attribute{"origin", std::vector<double>{1, 2, 3}}));
}

}  // namespace
}  // namespace silo::store
