// Internal to silo_store: a thin RAII layer over the HDF5 C API and the few operations the writer and
// reader share. Nothing outside app/store/ includes this (public headers stay free of <hdf5.h>).
//
// Errors: every HDF5 call is checked; a failure throws StoreError with our context plus the innermost
// message of HDF5's error stack. HDF5's own printing of its stack is switched off per thread
// (the Debian build is thread-safe, which makes the error stack and its auto-print per thread).
#pragma once
#include <hdf5.h>

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "app/store/attribute.h"
#include "app/store/store_error.h"

namespace silo::store::h5 {

/// Turn off HDF5's printing of its error stack for the calling thread (cheap after the first call).
void silence_errors();

/// The innermost message on this thread's HDF5 error stack ("" if empty); clears the stack.
std::string last_error();

/// Owns one HDF5 identifier and closes it with the matching H5*close.
class Handle {
 public:
  Handle() = default;
  /// Take ownership of `id` (a negative id means "none").
  explicit Handle(hid_t id) : id_(id) {}
  Handle(Handle&& other) noexcept : id_(other.release()) {}
  Handle& operator=(Handle&& other) noexcept;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() { reset(); }

  /// The identifier (negative if none).
  hid_t get() const { return id_; }
  /// True if it holds a valid identifier.
  explicit operator bool() const { return id_ >= 0; }
  /// Give up ownership without closing.
  hid_t release();
  /// Close now.
  void reset();

 private:
  hid_t id_ = -1;
};

/// Throw StoreError("<context>: <hdf5 message>") if `id` is negative, else wrap it.
Handle check(hid_t id, const std::string& context);
/// Throw StoreError if `status` is negative.
void check(herr_t status, const std::string& context);

/// The native in-memory HDF5 type of T (double, float, int8, int32, int64, uint64).
template <class T>
hid_t native_type();
template <> hid_t native_type<double>();
template <> hid_t native_type<float>();
template <> hid_t native_type<std::int8_t>();
template <> hid_t native_type<std::int32_t>();
template <> hid_t native_type<std::int64_t>();
template <> hid_t native_type<std::uint64_t>();

/// True if `path` (absolute, e.g. "/spacetime/vy") exists as a link below `file`, every parent included.
bool exists(hid_t file, const std::string& path);

/// Create (or open, if it exists) a group; parents must exist.
Handle ensure_group(hid_t file, const std::string& path);

/// Write a scalar attribute, replacing one of the same name.
void write_attribute(hid_t object, const Attribute& attribute);
/// Write a scalar fixed-length UTF-8 string attribute (null-terminated; "" is one NUL byte), replacing one
/// of the same name. h5py reads it as bytes, netCDF-4 readers (xarray) as text.
void write_fixed_string_attribute(hid_t object, const char* name, const std::string& text);
/// Read every scalar numeric or string attribute of an object (others are skipped), in name order.
std::vector<Attribute> read_attributes(hid_t object);
/// Read one scalar attribute, or nullopt if absent or not scalar.
std::optional<AttributeValue> read_attribute(hid_t object, const std::string& name);

/// Create a 1D dataset holding `count` elements from `data` (memory type `mem_type`, file type `file_type`).
/// deflate_level >= 1: chunked with shuffle + deflate; otherwise contiguous. Returns the open dataset.
Handle write_vector(hid_t parent, const std::string& name, hid_t mem_type, hid_t file_type, const void* data,
                  std::size_t count, int deflate_level);

/// Typed convenience for write_vector.
template <class T>
Handle write_vector(hid_t parent, const std::string& name, std::span<const T> data, hid_t file_type,
                    int deflate_level) {
  return write_vector(parent, name, native_type<T>(), file_type, data.data(), data.size(), deflate_level);
}

/// Make `dataset` an HDF5 dimension scale (H5DSset_scale) named `name`. netCDF-4 readers (xarray's
/// h5netcdf and netcdf4 engines) take the dimension's name from the dataset's own name, so pass that.
void make_dimension_scale(hid_t dataset, const char* name);
/// Attach dimension scale `scale` to dimension `dim` of `dataset` (H5DSattach_scale). The attachment
/// is two attributes (DIMENSION_LIST on the dataset, REFERENCE_LIST on the scale) written once; they
/// stay valid when either dataset is extended or cut back with H5Dset_extent.
void attach_dimension_scale(hid_t dataset, hid_t scale, unsigned dim);

/// Shape of a dataset (one entry per dimension).
std::vector<hsize_t> shape(hid_t dataset);

/// Throw StoreError naming file and path unless the dataset holds integers or floats.
void require_numbers(hid_t dataset, const std::string& file, const std::string& path);

/// Read a whole dataset converted to T, checking it is numeric. `file` and `path` name it in errors.
template <class T>
std::vector<T> read_all(hid_t dataset, const std::string& file, const std::string& path);

/// Read the first `rows` rows of a [rows x cols] (or, with cols = 1, a 1D) dataset into `out` (rows*cols
/// doubles) one chunk of rows at a time, stopping at the first block HDF5 cannot read (e.g. a chunk
/// damaged by a writer killed mid-flush). Returns the rows read.
hsize_t read_rows_prefix(hid_t dataset, hsize_t rows, hsize_t cols, double* out);

/// Rows [first, first + n) of a 1D or 2D dataset (`columns` values each; `rank` the dataset's) into out,
/// as `mem_type`, with transfer properties `dxpl`; false on a read error, whose HDF5 message goes to
/// `error` if given (the error stack is cleared either way).
bool read_rows(hid_t dataset, hid_t mem_type, hsize_t first, hsize_t n, hsize_t columns, int rank, hid_t dxpl, void* out,
               std::string* error = nullptr);

/// The first `n` rows of an extendible (1D or 2D) dataset that a checkpoint counts, for a file a kill may
/// have left inside a flush (app/store/store_cut_back.h). Every chunk but the one holding row n - 1 must
/// pass its checksum. That chunk, which the killed flush was rewriting, is read again without the check
/// if it fails it and is not compressed: an uncompressed chunk is rewritten in place with the same bytes
/// for the rows before the flush. Adds a note when it did; throws StoreError if the rows cannot be read.
template <class T>
std::vector<T> read_counted_rows(hid_t dataset, const std::string& path, hsize_t n, std::vector<std::string>& notes);

/// Open `path` in `file` as a dataset of the given rank, or throw StoreError naming file, path, expectation.
Handle open_dataset(hid_t file, const std::string& file_name, const std::string& path, int rank,
                    const std::string& expected);

/// Read a 1D dataset of a group into T, with an exact expected length (or any length if expected < 0).
template <class T>
std::vector<T> read_vector(hid_t file, const std::string& file_name, const std::string& path,
                           long long expected_length = -1);

}  // namespace silo::store::h5
