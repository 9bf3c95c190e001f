#include "app/store/h5_util.h"
#include "app/store/library.h"

#include <hdf5_hl.h>

#include <algorithm>
#include <sstream>

namespace silo::store {

void skip_library_shutdown_at_exit() { H5dont_atexit(); }

}  // namespace silo::store

namespace silo::store::h5 {

void silence_errors() {
  thread_local bool silenced = false;
  if (!silenced) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    silenced = true;
  }
}

namespace {

herr_t innermost_error(unsigned n, const H5E_error2_t* error, void* out) {
  if (n == 0 && error->desc) *static_cast<std::string*>(out) = error->desc;
  return 0;
}

std::string shape_text(const std::vector<hsize_t>& dims) {
  std::ostringstream s;
  s << '[';
  for (std::size_t i = 0; i < dims.size(); ++i) s << (i ? " x " : "") << dims[i];
  s << ']';
  return s.str();
}

}  // namespace

std::string last_error() {
  std::string message;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, innermost_error, &message);
  H5Eclear2(H5E_DEFAULT);
  return message;
}

Handle& Handle::operator=(Handle&& other) noexcept {
  if (this != &other) {
    reset();
    id_ = other.release();
  }
  return *this;
}

hid_t Handle::release() {
  const hid_t id = id_;
  id_ = -1;
  return id;
}

void Handle::reset() {
  if (id_ < 0) return;
  switch (H5Iget_type(id_)) {
    case H5I_FILE: H5Fclose(id_); break;
    case H5I_GROUP: H5Gclose(id_); break;
    case H5I_DATASET: H5Dclose(id_); break;
    case H5I_DATASPACE: H5Sclose(id_); break;
    case H5I_DATATYPE: H5Tclose(id_); break;
    case H5I_ATTR: H5Aclose(id_); break;
    case H5I_GENPROP_LST: H5Pclose(id_); break;
    default: H5Idec_ref(id_); break;
  }
  id_ = -1;
}

Handle check(hid_t id, const std::string& context) {
  if (id < 0) {
    const std::string detail = last_error();
    throw StoreError(context + (detail.empty() ? "" : " (HDF5: " + detail + ")"));
  }
  return Handle(id);
}

void check(herr_t status, const std::string& context) {
  if (status < 0) {
    const std::string detail = last_error();
    throw StoreError(context + (detail.empty() ? "" : " (HDF5: " + detail + ")"));
  }
}

template <> hid_t native_type<double>() { return H5T_NATIVE_DOUBLE; }
template <> hid_t native_type<float>() { return H5T_NATIVE_FLOAT; }
template <> hid_t native_type<std::int8_t>() { return H5T_NATIVE_INT8; }
template <> hid_t native_type<std::int32_t>() { return H5T_NATIVE_INT32; }
template <> hid_t native_type<std::int64_t>() { return H5T_NATIVE_INT64; }
template <> hid_t native_type<std::uint64_t>() { return H5T_NATIVE_UINT64; }

bool exists(hid_t file, const std::string& path) {
  // H5Lexists needs every intermediate link to exist, so walk the path one component at a time.
  std::string prefix;
  std::size_t start = 1;
  while (start <= path.size()) {
    std::size_t end = path.find('/', start);
    if (end == std::string::npos) end = path.size();
    prefix = path.substr(0, end);
    if (H5Lexists(file, prefix.c_str(), H5P_DEFAULT) <= 0) {
      H5Eclear2(H5E_DEFAULT);
      return false;
    }
    start = end + 1;
  }
  return true;
}

Handle ensure_group(hid_t file, const std::string& path) {
  if (exists(file, path)) return check(H5Gopen2(file, path.c_str(), H5P_DEFAULT), "cannot open group " + path);
  return check(H5Gcreate2(file, path.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
               "cannot create group " + path);
}

namespace {

Handle utf8_string_type() {
  Handle type = check(H5Tcopy(H5T_C_S1), "H5Tcopy");
  check(H5Tset_size(type.get(), H5T_VARIABLE), "H5Tset_size");
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), "H5Tset_cset");
  return type;
}

// Read an attribute into an AttributeValue: a scalar number or string (or a one-element array of
// rank >= 2, or a one-element string array: foreign files write those for scalars), or a rank-1
// numeric array of any length as a list of doubles; nullopt for other shapes and types.
std::optional<AttributeValue> read_attribute_value(hid_t attr) {
  Handle space = check(H5Aget_space(attr), "H5Aget_space");
  Handle type = check(H5Aget_type(attr), "H5Aget_type");
  const H5T_class_t type_class = H5Tget_class(type.get());
  const bool numeric = type_class == H5T_FLOAT || type_class == H5T_INTEGER;
  if (H5Sget_simple_extent_type(space.get()) == H5S_SIMPLE && H5Sget_simple_extent_ndims(space.get()) == 1 && numeric) {
    std::vector<double> values(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space.get())));
    if (!values.empty()) check(H5Aread(attr, H5T_NATIVE_DOUBLE, values.data()), "H5Aread");
    return values;
  }
  if (H5Sget_simple_extent_npoints(space.get()) != 1) return std::nullopt;
  switch (type_class) {
    case H5T_FLOAT: {
      double v = 0.0;
      check(H5Aread(attr, H5T_NATIVE_DOUBLE, &v), "H5Aread");
      return v;
    }
    case H5T_INTEGER: {
      std::int64_t v = 0;
      check(H5Aread(attr, H5T_NATIVE_INT64, &v), "H5Aread");
      return v;
    }
    case H5T_STRING: {
      if (H5Tis_variable_str(type.get()) > 0) {
        Handle mem = check(H5Tcopy(H5T_C_S1), "H5Tcopy");
        check(H5Tset_size(mem.get(), H5T_VARIABLE), "H5Tset_size");
        check(H5Tset_cset(mem.get(), H5Tget_cset(type.get())), "H5Tset_cset");
        char* text = nullptr;
        check(H5Aread(attr, mem.get(), &text), "H5Aread");
        std::string out = text ? text : "";
        H5free_memory(text);
        return out;
      }
      const std::size_t size = H5Tget_size(type.get());
      std::string out(size, '\0');
      check(H5Aread(attr, type.get(), out.data()), "H5Aread");
      // Fixed-length strings are null-terminated, null-padded or space-padded: trim the padding.
      out.resize(std::min(out.find('\0'), out.size()));
      if (H5Tget_strpad(type.get()) == H5T_STR_SPACEPAD)
        while (!out.empty() && out.back() == ' ') out.pop_back();
      return out;
    }
    default:
      return std::nullopt;
  }
}

herr_t collect_attribute(hid_t object, const char* name, const H5A_info_t*, void* out) {
  hid_t attr = H5Aopen(object, name, H5P_DEFAULT);
  if (attr < 0) return 0;
  Handle owned(attr);
  if (std::optional<AttributeValue> value = read_attribute_value(attr))
    static_cast<std::vector<Attribute>*>(out)->push_back(Attribute{name, std::move(*value)});
  return 0;
}

}  // namespace

void write_attribute(hid_t object, const Attribute& attribute) {
  const char* name = attribute.key.c_str();
  if (attribute.key.empty() || attribute.key.find('/') != std::string::npos)
    throw StoreError("attribute name '" + attribute.key + "' is empty or contains '/'");
  if (H5Aexists(object, name) > 0) check(H5Adelete(object, name), "cannot replace attribute " + attribute.key);
  Handle space = check(H5Screate(H5S_SCALAR), "H5Screate");
  const std::string context = "cannot write attribute " + attribute.key;
  if (const double* d = std::get_if<double>(&attribute.value)) {
    Handle attr = check(H5Acreate2(object, name, H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT), context);
    check(H5Awrite(attr.get(), H5T_NATIVE_DOUBLE, d), context);
  } else if (const std::int64_t* i = std::get_if<std::int64_t>(&attribute.value)) {
    Handle attr = check(H5Acreate2(object, name, H5T_STD_I64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT), context);
    check(H5Awrite(attr.get(), H5T_NATIVE_INT64, i), context);
  } else if (const std::vector<double>* list = std::get_if<std::vector<double>>(&attribute.value)) {
    // A 1-D float64 array; an empty list is a zero-length array (h5py reads it as an empty numpy array).
    const hsize_t n = list->size();
    Handle vector_space = check(H5Screate_simple(1, &n, nullptr), context);
    Handle attr =
        check(H5Acreate2(object, name, H5T_IEEE_F64LE, vector_space.get(), H5P_DEFAULT, H5P_DEFAULT), context);
    if (n > 0) check(H5Awrite(attr.get(), H5T_NATIVE_DOUBLE, list->data()), context);
  } else {
    const std::string& s = std::get<std::string>(attribute.value);
    Handle type = utf8_string_type();
    Handle attr = check(H5Acreate2(object, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), context);
    const char* text = s.c_str();
    check(H5Awrite(attr.get(), type.get(), &text), context);
  }
}

void write_fixed_string_attribute(hid_t object, const char* name, const std::string& text) {
  const std::string context = std::string("cannot write attribute ") + name;
  if (H5Aexists(object, name) > 0) check(H5Adelete(object, name), context);
  Handle type = check(H5Tcopy(H5T_C_S1), "H5Tcopy");
  check(H5Tset_size(type.get(), text.size() + 1), context);  // with the terminating NUL
  check(H5Tset_strpad(type.get(), H5T_STR_NULLTERM), context);
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), context);
  Handle space = check(H5Screate(H5S_SCALAR), "H5Screate");
  Handle attr = check(H5Acreate2(object, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), context);
  check(H5Awrite(attr.get(), type.get(), text.c_str()), context);
}

std::vector<Attribute> read_attributes(hid_t object) {
  std::vector<Attribute> out;
  hsize_t index = 0;
  check(H5Aiterate2(object, H5_INDEX_NAME, H5_ITER_INC, &index, collect_attribute, &out), "cannot list attributes");
  return out;
}

std::optional<AttributeValue> read_attribute(hid_t object, const std::string& name) {
  if (H5Aexists(object, name.c_str()) <= 0) {
    H5Eclear2(H5E_DEFAULT);
    return std::nullopt;
  }
  Handle attr = check(H5Aopen(object, name.c_str(), H5P_DEFAULT), "cannot open attribute " + name);
  return read_attribute_value(attr.get());
}

Handle write_vector(hid_t parent, const std::string& name, hid_t mem_type, hid_t file_type, const void* data,
                    std::size_t count, int deflate_level) {
  const hsize_t dims[1] = {count};
  Handle space = check(H5Screate_simple(1, dims, nullptr), "H5Screate_simple");
  Handle dcpl = check(H5Pcreate(H5P_DATASET_CREATE), "H5Pcreate");
  if (count > 0) {
    // About 64 KiB per chunk: large enough to compress well, small enough to read a slice cheaply;
    // a Fletcher32 checksum per chunk, verified on every read (a flipped bit is a read error).
    const std::size_t element = H5Tget_size(mem_type);
    const hsize_t chunk[1] = {std::min<hsize_t>(count, std::max<std::size_t>(1, 65536 / element))};
    check(H5Pset_chunk(dcpl.get(), 1, chunk), "H5Pset_chunk");
    if (deflate_level >= 1) {
      check(H5Pset_shuffle(dcpl.get()), "H5Pset_shuffle");
      check(H5Pset_deflate(dcpl.get(), static_cast<unsigned>(deflate_level)), "H5Pset_deflate");
    }
    check(H5Pset_fletcher32(dcpl.get()), "H5Pset_fletcher32");
  }
  const std::string context = "cannot write dataset " + name;
  Handle dataset =
      check(H5Dcreate2(parent, name.c_str(), file_type, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT), context);
  if (count > 0) check(H5Dwrite(dataset.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), context);
  return dataset;
}

void make_dimension_scale(hid_t dataset, const char* name) {
  check(H5DSset_scale(dataset, name), std::string("cannot make a dimension scale of ") + name);
}

void attach_dimension_scale(hid_t dataset, hid_t scale, unsigned dim) {
  check(H5DSattach_scale(dataset, scale, dim), "cannot attach a dimension scale to dimension " + std::to_string(dim));
}

std::vector<hsize_t> shape(hid_t dataset) {
  Handle space = check(H5Dget_space(dataset), "H5Dget_space");
  const int rank = H5Sget_simple_extent_ndims(space.get());
  check(static_cast<herr_t>(rank), "H5Sget_simple_extent_ndims");
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  if (rank > 0) H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  return dims;
}

void require_numbers(hid_t dataset, const std::string& file, const std::string& path) {
  Handle type = check(H5Dget_type(dataset), "H5Dget_type");
  const H5T_class_t type_class = H5Tget_class(type.get());
  if (type_class != H5T_INTEGER && type_class != H5T_FLOAT)
    throw StoreError("'" + file + "': dataset '" + path + "' does not hold numbers (expected integers or floats)");
}

template <class T>
std::vector<T> read_all(hid_t dataset, const std::string& file, const std::string& path) {
  require_numbers(dataset, file, path);
  std::size_t count = 1;
  for (hsize_t d : shape(dataset)) count *= static_cast<std::size_t>(d);
  std::vector<T> out(count);
  if (count > 0)
    check(H5Dread(dataset, native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()),
          "'" + file + "': cannot read dataset '" + path + "'");
  return out;
}

template std::vector<double> read_all<double>(hid_t, const std::string&, const std::string&);
template std::vector<float> read_all<float>(hid_t, const std::string&, const std::string&);
template std::vector<std::int8_t> read_all<std::int8_t>(hid_t, const std::string&, const std::string&);
template std::vector<std::int32_t> read_all<std::int32_t>(hid_t, const std::string&, const std::string&);
template std::vector<std::int64_t> read_all<std::int64_t>(hid_t, const std::string&, const std::string&);
template std::vector<std::uint64_t> read_all<std::uint64_t>(hid_t, const std::string&, const std::string&);

hsize_t read_rows_prefix(hid_t dataset, hsize_t rows, hsize_t cols, double* out) {
  hsize_t block = rows;
  Handle dcpl = check(H5Dget_create_plist(dataset), "H5Dget_create_plist");
  if (H5Pget_layout(dcpl.get()) == H5D_CHUNKED) {
    hsize_t chunk[2] = {1, 1};
    if (H5Pget_chunk(dcpl.get(), 2, chunk) == 2) block = std::max<hsize_t>(1, chunk[0]);
  }
  Handle file_space = check(H5Dget_space(dataset), "H5Dget_space");
  const int rank = H5Sget_simple_extent_ndims(file_space.get()) == 1 ? 1 : 2;
  hsize_t done = 0;
  while (done < rows) {
    const hsize_t n = std::min(block, rows - done);
    const hsize_t start[2] = {done, 0}, count[2] = {n, cols};
    check(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr), "H5Sselect");
    Handle mem_space = check(H5Screate_simple(rank, count, nullptr), "H5Screate_simple");
    if (H5Dread(dataset, H5T_NATIVE_DOUBLE, mem_space.get(), file_space.get(), H5P_DEFAULT, out + done * cols) < 0) {
      last_error();
      break;
    }
    done += n;
  }
  return done;
}

namespace {

bool has_filter(hid_t dataset, H5Z_filter_t filter) {
  Handle dcpl = check(H5Dget_create_plist(dataset), "H5Dget_create_plist");
  const int n = H5Pget_nfilters(dcpl.get());
  for (int k = 0; k < n; ++k) {
    unsigned flags = 0, config = 0;
    std::size_t n_values = 0;
    if (H5Pget_filter2(dcpl.get(), static_cast<unsigned>(k), &flags, &n_values, nullptr, 0, nullptr, &config) == filter)
      return true;
  }
  return false;
}

}  // namespace

bool read_rows(hid_t dataset, hid_t mem_type, hsize_t first, hsize_t n, hsize_t columns, int rank, hid_t dxpl, void* out,
               std::string* error) {
  if (n == 0) return true;
  Handle file_space = check(H5Dget_space(dataset), "H5Dget_space");
  const hsize_t start[2] = {first, 0}, count[2] = {n, columns};
  check(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr), "H5Sselect");
  Handle mem_space = check(H5Screate_simple(rank, count, nullptr), "H5Screate_simple");
  if (H5Dread(dataset, mem_type, mem_space.get(), file_space.get(), dxpl, out) >= 0) return true;
  const std::string message = last_error();
  if (error) *error = message;
  return false;
}


template <class T>
std::vector<T> read_counted_rows(hid_t dataset, const std::string& path, hsize_t n, std::vector<std::string>& notes) {
  const std::vector<hsize_t> dims = shape(dataset);
  const int rank = static_cast<int>(dims.size());
  if (rank < 1 || rank > 2) throw StoreError(path + " is not a 1D or 2D dataset");
  const hsize_t columns = rank == 2 ? dims[1] : 1;
  if (dims[0] < n)
    throw StoreError(path + " has " + std::to_string(dims[0]) + " rows, but the checkpoint counts " + std::to_string(n));
  std::vector<T> out(n * columns);
  if (n == 0) return out;
  Handle dcpl = check(H5Dget_create_plist(dataset), "H5Dget_create_plist");
  hsize_t chunk[2] = {n, columns};
  if (H5Pget_layout(dcpl.get()) == H5D_CHUNKED) H5Pget_chunk(dcpl.get(), rank, chunk);
  const hsize_t tail = (n - 1) / std::max<hsize_t>(1, chunk[0]) * chunk[0];
  const hid_t mem = native_type<T>();
  if (!read_rows(dataset, mem, 0, tail, columns, rank, H5P_DEFAULT, out.data()))
    throw StoreError(path + " is damaged in its first " + std::to_string(tail) + " rows");
  T* tail_out = out.data() + tail * columns;
  if (read_rows(dataset, mem, tail, n - tail, columns, rank, H5P_DEFAULT, tail_out)) return out;
  const std::string rows = "rows " + std::to_string(tail) + "-" + std::to_string(n - 1);
  if (has_filter(dataset, H5Z_FILTER_DEFLATE))
    throw StoreError(path + ": the chunk that holds " + rows + " is damaged and compressed, so those rows are lost");
  Handle dxpl = check(H5Pcreate(H5P_DATASET_XFER), "H5Pcreate");
  check(H5Pset_edc_check(dxpl.get(), H5Z_DISABLE_EDC), "H5Pset_edc_check");
  if (!read_rows(dataset, mem, tail, n - tail, columns, rank, dxpl.get(), tail_out))
    throw StoreError(path + ": " + rows + " cannot be read");
  notes.push_back(path + ": the chunk holding " + rows +
                  " failed its checksum (its rewrite was cut by the kill); those rows were read without it");
  return out;
}

template std::vector<double> read_counted_rows<double>(hid_t, const std::string&, hsize_t, std::vector<std::string>&);
template std::vector<std::int32_t> read_counted_rows<std::int32_t>(hid_t, const std::string&, hsize_t,
                                                                   std::vector<std::string>&);

Handle open_dataset(hid_t file, const std::string& file_name, const std::string& path, int rank,
                    const std::string& expected) {
  if (!exists(file, path))
    throw StoreError("'" + file_name + "' has no dataset '" + path + "' (expected " + expected + ")");
  Handle object = check(H5Oopen(file, path.c_str(), H5P_DEFAULT), "'" + file_name + "': cannot open '" + path + "'");
  if (H5Iget_type(object.get()) != H5I_DATASET)
    throw StoreError("'" + file_name + "': '" + path + "' is not a dataset (expected " + expected + ")");
  const std::vector<hsize_t> dims = shape(object.get());
  if (static_cast<int>(dims.size()) != rank)
    throw StoreError("'" + file_name + "': dataset '" + path + "' has shape " + shape_text(dims) + ", expected rank " +
                     std::to_string(rank) + " (" + expected + ")");
  return object;
}

template <class T>
std::vector<T> read_vector(hid_t file, const std::string& file_name, const std::string& path,
                           long long expected_length) {
  const std::string expected = expected_length < 0 ? std::string("a 1D array")
                                                   : "a 1D array of " + std::to_string(expected_length) + " values";
  Handle dataset = open_dataset(file, file_name, path, 1, expected);
  const hsize_t length = shape(dataset.get())[0];
  if (expected_length >= 0 && length != static_cast<hsize_t>(expected_length))
    throw StoreError("'" + file_name + "': dataset '" + path + "' has " + std::to_string(length) + " values, expected " +
                     std::to_string(expected_length));
  return read_all<T>(dataset.get(), file_name, path);
}

template std::vector<double> read_vector<double>(hid_t, const std::string&, const std::string&, long long);
template std::vector<std::int32_t> read_vector<std::int32_t>(hid_t, const std::string&, const std::string&, long long);
template std::vector<std::int64_t> read_vector<std::int64_t>(hid_t, const std::string&, const std::string&, long long);

}  // namespace silo::store::h5
