#include "app/store/store_reader.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <string>

#include "app/store/h5_util.h"
#include "app/store/layout.h"

namespace silo::store {

namespace {

using h5::check;
using h5::Handle;

std::string shape_text(hsize_t a, hsize_t b) { return "[" + std::to_string(a) + " x " + std::to_string(b) + "]"; }

// A whole-number group name ("000042" -> 42), or nullopt.
std::optional<std::int64_t> parse_index(const std::string& name) {
  if (name.empty() || !std::all_of(name.begin(), name.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return std::nullopt;
  errno = 0;
  const long long v = std::strtoll(name.c_str(), nullptr, 10);
  if (errno != 0) return std::nullopt;
  return v;
}

// True if a dataset's first dimension is unlimited (appended to by a writer).
bool extendible(hid_t dataset) {
  Handle space = check(H5Dget_space(dataset), "H5Dget_space");
  hsize_t dims[2] = {0, 0}, max_dims[2] = {0, 0};
  if (H5Sget_simple_extent_ndims(space.get()) < 1 || H5Sget_simple_extent_ndims(space.get()) > 2) return false;
  H5Sget_simple_extent_dims(space.get(), dims, max_dims);
  return max_dims[0] == H5S_UNLIMITED;
}

herr_t collect_link(hid_t, const char* name, const H5L_info_t*, void* out) {
  static_cast<std::vector<std::string>*>(out)->push_back(name);
  return 0;
}

// A number attribute's value; a one-element list (a foreign file's 1-element array) counts as a number.
double number_or(const std::optional<AttributeValue>& v, double fallback) {
  if (!v) return fallback;
  if (const std::vector<double>* l = std::get_if<std::vector<double>>(&*v)) return l->size() == 1 ? (*l)[0] : fallback;
  if (const double* d = std::get_if<double>(&*v)) return *d;
  if (const std::int64_t* i = std::get_if<std::int64_t>(&*v)) return static_cast<double>(*i);
  return fallback;
}

std::int64_t integer_or(const std::optional<AttributeValue>& v, std::int64_t fallback) {
  if (!v) return fallback;
  if (const std::int64_t* i = std::get_if<std::int64_t>(&*v)) return *i;
  if (const double* d = std::get_if<double>(&*v)) return static_cast<std::int64_t>(*d);
  if (const std::vector<double>* l = std::get_if<std::vector<double>>(&*v))
    return l->size() == 1 ? static_cast<std::int64_t>((*l)[0]) : fallback;
  return fallback;
}

// An error name of a file written before issue 14, "<name>_<unit>_err" (front_speed_m_per_s_err), as
// summary.json spells it, "<name>_err_<unit>" (front_speed_err_m_per_s); other names unchanged.
std::string json_wave_name(const std::string& key) {
  const std::string err = "_err";
  if (key.size() <= err.size() || key.compare(key.size() - err.size(), err.size(), err) != 0) return key;
  const std::string base = key.substr(0, key.size() - err.size());
  for (const char* unit : {"_m_per_s", "_hz", "_m"}) {
    const std::string u = unit;
    if (base.size() > u.size() && base.compare(base.size() - u.size(), u.size(), u) == 0)
      return base.substr(0, base.size() - u.size()) + err + u;
  }
  return key;
}

}  // namespace

struct StoreReader::Impl {
  std::filesystem::path path;
  std::string name;
  Handle file;

  std::string where() const { return "'" + name + "'"; }

  // The spacetime columns the newest checkpoint whose counts can be read records (nullopt if none).
  std::optional<std::int64_t> counted_columns() const {
    for (const char* group : {layout::kCheckpoint, layout::kCheckpointPrevious}) {
      if (!h5::exists(file.get(), group)) continue;
      const hid_t g = H5Gopen2(file.get(), group, H5P_DEFAULT);
      if (g < 0) continue;
      Handle owned(g);
      const std::optional<AttributeValue> v = h5::read_attribute(g, "spacetime_columns");
      if (v && std::holds_alternative<std::int64_t>(*v)) return std::get<std::int64_t>(*v);
    }
    h5::last_error();
    return std::nullopt;
  }

  Handle open_group(const std::string& group_path, const std::string& expected) const {
    if (!h5::exists(file.get(), group_path))
      throw StoreError(where() + " has no group '" + group_path + "' (expected " + expected + ")");
    Handle object =
        check(H5Oopen(file.get(), group_path.c_str(), H5P_DEFAULT), where() + ": cannot open '" + group_path + "'");
    if (H5Iget_type(object.get()) != H5I_GROUP)
      throw StoreError(where() + ": '" + group_path + "' is not a group (expected " + expected + ")");
    return object;
  }

  // A table of fronts stored as parallel 1D datasets in group f (empty if it has none).
  std::vector<WaveFrontRecord> front_columns(const std::string& f) const {
    std::vector<WaveFrontRecord> out;
    if (!h5::exists(file.get(), f + "/id")) return out;
    const std::vector<std::int64_t> id = vec<std::int64_t>(f + "/id");
    const long long n = static_cast<long long>(id.size());
    auto reals = [&](const char* field) { return vec<double>(f + "/" + field, n); };
    // The final report's fronts are named as in summary.json (death_*); live fronts, and the final
    // fronts of files before issue 14, say end_*.
    const bool death = h5::exists(file.get(), f + "/death_time_s");
    auto ints = [&](const char* field) {
      return h5::exists(file.get(), f + "/" + field) ? vec<std::int64_t>(f + "/" + field, n)
                                                     : std::vector<std::int64_t>(static_cast<std::size_t>(n), 0);
    };
    const auto bt = reals("birth_time_s"), bh = reals("birth_height_m"), sp = reals("speed_m_per_s"),
               se = reals("speed_err_m_per_s"), et = reals(death ? "death_time_s" : "end_time_s"),
               eh = reals(death ? "death_height_m" : "end_height_m"),
               am = reals("amplitude_m_per_s");
    const auto po = ints("polarity"), np = ints("n_points"), kd = ints("kind");
    for (long long k = 0; k < n; ++k)
      out.push_back({id[k], bt[k], bh[k], sp[k], se[k], et[k], eh[k], am[k], po[k], np[k], kd[k]});
    return out;
  }

  // (index, link name) of every group under /frames whose name is a whole number, by index.
  std::vector<std::pair<std::int64_t, std::string>> frame_links() const {
    std::vector<std::pair<std::int64_t, std::string>> out;
    if (!h5::exists(file.get(), layout::kFrames)) return out;
    Handle g = open_group(layout::kFrames, "a group of frames");
    std::vector<std::string> names;
    hsize_t index = 0;
    check(H5Literate(g.get(), H5_INDEX_NAME, H5_ITER_INC, &index, collect_link, &names),
          where() + ": cannot list " + layout::kFrames);
    for (const std::string& n : names)
      if (const std::optional<std::int64_t> i = parse_index(n)) out.emplace_back(*i, n);
    std::sort(out.begin(), out.end());
    return out;
  }

  template <class T>
  std::vector<T> vec(const std::string& p, long long expected_length = -1) const {
    return h5::read_vector<T>(file.get(), name, p, expected_length);
  }
};

StoreReader::StoreReader(const std::filesystem::path& path) : impl_(std::make_unique<Impl>()) {
  h5::silence_errors();
  Impl& m = *impl_;
  m.path = path;
  m.name = path.string();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw StoreError("cannot open '" + m.name + "': no such file");
  if (std::filesystem::is_directory(path, ec)) throw StoreError("cannot open '" + m.name + "': it is a directory");
  const htri_t is_hdf5 = H5Fis_hdf5(m.name.c_str());
  if (is_hdf5 <= 0) {
    h5::last_error();  // clear the stack
    throw StoreError("cannot open '" + m.name + "': not an HDF5 file");
  }
  m.file = check(H5Fopen(m.name.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), "cannot open '" + m.name + "'");
}

StoreReader::~StoreReader() = default;
StoreReader::StoreReader(StoreReader&&) noexcept = default;
StoreReader& StoreReader::operator=(StoreReader&&) noexcept = default;

const std::filesystem::path& StoreReader::path() const { return impl_->path; }

bool StoreReader::written_by_silo() const {
  h5::silence_errors();
  return h5::read_attribute(impl_->file.get(), layout::kFormatAttribute).has_value();
}

std::string StoreReader::format() const {
  h5::silence_errors();
  const std::optional<AttributeValue> v = h5::read_attribute(impl_->file.get(), layout::kFormatAttribute);
  const std::string* text = v ? std::get_if<std::string>(&*v) : nullptr;
  return text ? *text : std::string();
}

bool StoreReader::scene_text_is_quoted() const { return format() == layout::kFormatValueQuotedScene; }

bool StoreReader::has_spacetime() const {
  h5::silence_errors();
  const hid_t f = impl_->file.get();
  return h5::exists(f, layout::kSpacetimeVy) && h5::exists(f, layout::kSpacetimeTime) &&
         h5::exists(f, layout::kSpacetimeHeight);
}

SpacetimeData StoreReader::read_spacetime() const {
  h5::silence_errors();
  const Impl& m = *impl_;
  const hid_t f = m.file.get();
  Handle vy = h5::open_dataset(f, m.name, layout::kSpacetimeVy, 2, "a [time x height] array of vertical velocity, m/s");
  const std::vector<hsize_t> dims = h5::shape(vy.get());
  const hsize_t n_time = dims[0], n_height = dims[1];
  const std::string vy_shape = std::string(layout::kSpacetimeVy) + " " + shape_text(n_time, n_height);

  SpacetimeData out;
  // A writer killed inside a flush can leave time, vy and phi extended to different lengths (HDF5
  // writes their extents in no fixed order); the rows all three hold are kept, with a warning.
  hsize_t n_rows = n_time;
  std::string uneven;
  Handle t = h5::open_dataset(f, m.name, layout::kSpacetimeTime, 1, "a 1D array of sample times, s");
  {
    const hsize_t n = h5::shape(t.get())[0];
    if (n != n_time) {
      if (!extendible(t.get()) || !extendible(vy.get()))  // not appended by a writer: no cut flush
        throw StoreError(m.where() + ": dataset '" + layout::kSpacetimeTime + "' has " + std::to_string(n) +
                         " values, expected " + std::to_string(n_time) + " (one per row of " + vy_shape + ")");
      uneven = std::string(layout::kSpacetimeTime) + " has " + std::to_string(n) + " rows, " + vy_shape;
      n_rows = std::min(n_rows, n);
    }
  }
  {
    Handle h = h5::open_dataset(f, m.name, layout::kSpacetimeHeight, 1, "a 1D array of bin heights, m");
    const hsize_t n = h5::shape(h.get())[0];
    if (n != n_height)
      throw StoreError(m.where() + ": dataset '" + layout::kSpacetimeHeight + "' has " + std::to_string(n) +
                       " values, expected " + std::to_string(n_height) + " (one per column of " + vy_shape + ")");
    out.height_m = h5::read_all<double>(h.get(), m.name, layout::kSpacetimeHeight);
  }
  struct Field {
    const char* path;
    hid_t dataset;
    hsize_t columns;
    std::vector<double>* values;
  };
  std::vector<Field> fields = {{layout::kSpacetimeTime, t.get(), 1, &out.time_s},
                               {layout::kSpacetimeVy, vy.get(), n_height, &out.vy_m_per_s}};
  Handle phi;
  if (h5::exists(f, layout::kSpacetimePhi)) {
    phi = h5::open_dataset(f, m.name, layout::kSpacetimePhi, 2, "a [time x height] array like " + vy_shape);
    const std::vector<hsize_t> pd = h5::shape(phi.get());
    if (pd[1] != n_height || (pd[0] != n_time && (!extendible(phi.get()) || !extendible(vy.get()))))
      throw StoreError(m.where() + ": dataset '" + layout::kSpacetimePhi + "' has shape " + shape_text(pd[0], pd[1]) +
                       ", expected the shape of " + vy_shape);
    if (pd[0] != n_time) {
      uneven += std::string(uneven.empty() ? "" : "; ") + layout::kSpacetimePhi + " has " + std::to_string(pd[0]) +
                " rows, " + vy_shape;
      n_rows = std::min(n_rows, pd[0]);
    }
    fields.push_back({layout::kSpacetimePhi, phi.get(), n_height, &out.phi});
  }
  // A writer killed inside a flush can leave the newest (tail) chunk of a dataset failing its checksum;
  // everything before it is intact. Read chunk by chunk and keep the readable prefix, with a warning.
  for (const Field& field : fields) h5::require_numbers(field.dataset, m.name, field.path);
  hsize_t good_rows = n_rows;
  std::string damaged;
  for (const Field& field : fields) {
    field.values->assign(static_cast<std::size_t>(n_rows * field.columns), 0.0);
    const hsize_t rows = h5::read_rows_prefix(field.dataset, n_rows, field.columns, field.values->data());
    if (rows < good_rows) good_rows = rows, damaged = field.path;
  }
  // The rows of that chunk that a checkpoint counts were flushed before the kill (StoreWriter flushes a
  // checkpoint after what it counts): they are read without the checksum, as --resume does.
  std::string recovered;
  if (good_rows < n_rows)
    if (const std::optional<std::int64_t> counted = m.counted_columns(); counted && *counted > 0) {
      const hsize_t n = std::min(n_rows, static_cast<hsize_t>(*counted));
      if (n > good_rows) {
        try {
          std::vector<std::string> notes;
          std::vector<std::vector<double>> values;
          for (const Field& field : fields) values.push_back(h5::read_counted_rows<double>(field.dataset, field.path, n, notes));
          for (std::size_t k = 0; k < fields.size(); ++k) std::copy(values[k].begin(), values[k].end(), fields[k].values->begin());
          recovered = "; the first " + std::to_string(n) + " rows, which the checkpoint counts, are whole (read without "
                      "the checksum of that chunk)";
          good_rows = n;
        } catch (const StoreError&) {
          // damage before the counted rows: keep the readable prefix
        }
      }
    }
  if (!uneven.empty())
    out.warning = m.where() + ": the spacetime datasets have different lengths (" + uneven +
                  "; a writer killed while extending them?); returning the first " + std::to_string(n_rows) + " rows";
  if (good_rows < n_rows)
    out.warning += std::string(out.warning.empty() ? "" : ". ") + m.where() + ": dataset '" + damaged +
                   "' is unreadable from row " + std::to_string(good_rows) + " of " + std::to_string(n_time) +
                   " on (a writer killed while flushing?)" + recovered + "; returning the first " +
                   std::to_string(good_rows) + " rows";
  out.time_s.resize(good_rows);
  out.vy_m_per_s.resize(good_rows * n_height);
  if (!out.phi.empty()) out.phi.resize(good_rows * n_height);
  return out;
}

SpacetimeData StoreReader::read_spacetime_rows(std::size_t first, std::size_t count) const {
  h5::silence_errors();
  const Impl& m = *impl_;
  const hid_t f = m.file.get();
  Handle vy = h5::open_dataset(f, m.name, layout::kSpacetimeVy, 2, "a [time x height] array of vertical velocity, m/s");
  Handle t = h5::open_dataset(f, m.name, layout::kSpacetimeTime, 1, "a 1D array of sample times, s");
  const std::vector<hsize_t> dims = h5::shape(vy.get());
  const hsize_t rows = std::min<hsize_t>(dims[0], h5::shape(t.get())[0]);
  const hsize_t start = std::min<hsize_t>(first, rows), n = std::min<hsize_t>(count, rows - start);
  SpacetimeData out;
  out.height_m = h5::read_vector<double>(f, m.name, layout::kSpacetimeHeight, static_cast<long long>(dims[1]));
  auto read = [&](hid_t dataset, const char* path, hsize_t columns, int rank, std::vector<double>& values) {
    h5::require_numbers(dataset, m.name, path);
    values.assign(static_cast<std::size_t>(n * columns), 0.0);
    std::string error;
    if (!h5::read_rows(dataset, H5T_NATIVE_DOUBLE, start, n, columns, rank, H5P_DEFAULT, values.data(), &error))
      throw StoreError(m.where() + ": cannot read rows " + std::to_string(start) + "-" + std::to_string(start + n - 1) +
                       " of " + path + (error.empty() ? "" : " (HDF5: " + error + ")"));
  };
  read(t.get(), layout::kSpacetimeTime, 1, 1, out.time_s);
  read(vy.get(), layout::kSpacetimeVy, dims[1], 2, out.vy_m_per_s);
  if (h5::exists(f, layout::kSpacetimePhi)) {
    Handle phi = h5::open_dataset(f, m.name, layout::kSpacetimePhi, 2, "a [time x height] array like vy");
    read(phi.get(), layout::kSpacetimePhi, dims[1], 2, out.phi);
  }
  return out;
}

std::vector<Attribute> StoreReader::read_scene_attributes() const {
  h5::silence_errors();
  const Impl& m = *impl_;
  if (!h5::exists(m.file.get(), layout::kScene)) return {};
  Handle g = m.open_group(layout::kScene, "a group whose attributes are the scene parameters");
  return h5::read_attributes(g.get());
}

ExitRecords StoreReader::read_exits() const {
  h5::silence_errors();
  const Impl& m = *impl_;
  ExitRecords out;
  if (!h5::exists(m.file.get(), layout::kDischargeTime)) return out;
  out.time_s = m.vec<double>(layout::kDischargeTime);
  const long long n = static_cast<long long>(out.time_s.size());
  if (h5::exists(m.file.get(), layout::kDischargeTag)) out.tag = m.vec<std::int32_t>(layout::kDischargeTag, n);
  if (h5::exists(m.file.get(), layout::kDischargeCount)) {
    out.count = m.vec<std::int64_t>(layout::kDischargeCount, n);
  } else {
    for (long long k = 0; k < n; ++k) out.count.push_back(k + 1);
  }
  return out;
}

std::vector<FrameInfo> StoreReader::list_frames() const {
  h5::silence_errors();
  const Impl& m = *impl_;
  std::vector<FrameInfo> out;
  for (const auto& [index, link] : m.frame_links()) {
    const std::string p = std::string(layout::kFrames) + "/" + link;
    Handle frame(H5Oopen(m.file.get(), p.c_str(), H5P_DEFAULT));
    if (!frame || H5Iget_type(frame.get()) != H5I_GROUP) {
      h5::last_error();
      continue;  // a dataset or broken link named like a number: not a frame
    }
    FrameInfo info;
    info.index = index;
    info.time_s = number_or(h5::read_attribute(frame.get(), "time_s"), 0.0);
    if (h5::exists(m.file.get(), p + "/tag")) {
      Handle tag = check(H5Dopen2(frame.get(), "tag", H5P_DEFAULT), m.where() + ": cannot open " + p + "/tag");
      const std::vector<hsize_t> d = h5::shape(tag.get());
      info.particles = d.empty() ? 0 : static_cast<std::int64_t>(d[0]);
    }
    out.push_back(info);
  }
  return out;
}

sim::Snapshot StoreReader::read_frame(std::int64_t index) const {
  h5::silence_errors();
  const Impl& m = *impl_;
  // Our writer pads to six digits; any zero padding a foreign writer chose is accepted.
  std::string p;
  for (const auto& [i, link] : m.frame_links())
    if (i == index) p = std::string(layout::kFrames) + "/" + link;
  if (p.empty())
    throw StoreError(m.where() + " has no frame " + std::to_string(index) + " (expected a group " + layout::kFrames +
                     "/" + std::to_string(index) + ", zero-padded)");
  Handle frame = m.open_group(p, "a frame group");
  sim::Snapshot s;
  s.time_s = number_or(h5::read_attribute(frame.get(), "time_s"), 0.0);
  s.step = integer_or(h5::read_attribute(frame.get(), "step"), 0);
  s.outlet_open = integer_or(h5::read_attribute(frame.get(), "outlet_open"), 0) != 0;
  s.discharged = integer_or(h5::read_attribute(frame.get(), "discharged"), 0);
  s.tag = m.vec<std::int32_t>(p + "/tag");
  const long long n = static_cast<long long>(s.tag.size());
  s.x = m.vec<double>(p + "/x", n);
  s.y = m.vec<double>(p + "/y", n);
  s.z = m.vec<double>(p + "/z", n);
  s.vx = m.vec<double>(p + "/vx", n);
  s.vy = m.vec<double>(p + "/vy", n);
  s.vz = m.vec<double>(p + "/vz", n);
  s.radius = m.vec<double>(p + "/radius", n);
  return s;
}

bool StoreReader::has_checkpoint() const {
  h5::silence_errors();
  return h5::exists(impl_->file.get(), layout::kCheckpoint);
}

bool StoreReader::has_group(const std::string& path) const {
  h5::silence_errors();
  return h5::exists(impl_->file.get(), path);
}

std::vector<Attribute> StoreReader::read_checkpoint_attributes(const std::string& group) const {
  h5::silence_errors();
  Handle g = impl_->open_group(group.c_str(), "a checkpoint written by silo");
  return h5::read_attributes(g.get());
}

sim::Checkpoint StoreReader::read_checkpoint(const std::string& group) const {
  h5::silence_errors();
  const Impl& m = *impl_;
  const std::string base = group;
  Handle g = m.open_group(base, "a checkpoint written by silo");
  sim::Checkpoint c;
  auto require = [&](const char* attr) {
    std::optional<AttributeValue> v = h5::read_attribute(g.get(), attr);
    if (!v) throw StoreError(m.where() + ": group '" + base + "' lacks attribute '" + attr + "'");
    return v;
  };
  c.step = integer_or(require("step"), 0);
  c.time_s = number_or(require("time_s"), 0.0);
  c.outlet_open = integer_or(require("outlet_open"), 0) != 0;
  {
    // The RNG state is a full uint64: read it as such (AttributeValue holds int64 only).
    if (H5Aexists(g.get(), "rng_state") <= 0)
      throw StoreError(m.where() + ": group '" + base + "' lacks attribute 'rng_state'");
    Handle a = check(H5Aopen(g.get(), "rng_state", H5P_DEFAULT), m.where() + ": cannot open rng_state");
    check(H5Aread(a.get(), H5T_NATIVE_UINT64, &c.rng_state), m.where() + ": cannot read rng_state");
  }
  c.tag = m.vec<std::int32_t>(base + "/tag");
  const long long n = static_cast<long long>(c.tag.size());
  auto per_particle = [&](const char* field) { return m.vec<double>(base + "/" + field, n); };
  for (const sim::CheckpointParticleField& field : sim::kCheckpointParticleFields) c.*field.member = per_particle(field.name);
  if (const std::optional<AttributeValue> ids = h5::read_attribute(g.get(), "wall_ids")) {
    const std::string* text = std::get_if<std::string>(&*ids);
    if (!text) throw StoreError(m.where() + ": attribute '" + base + "/wall_ids' is not text");
    std::string id;
    for (char ch : *text) {
      if (ch == ',') c.wall_ids.push_back(id), id.clear();
      else id += ch;
    }
    c.wall_ids.push_back(id);
  }
  c.wall_history = m.vec<double>(base + "/wall_history");
  if (n > 0 && c.wall_history.size() % (3 * static_cast<std::size_t>(n)) != 0)
    throw StoreError(m.where() + ": dataset '" + base + "/wall_history' has " + std::to_string(c.wall_history.size()) +
                     " values, expected a multiple of 3 x " + std::to_string(n) + " particles");
  c.pair_tag_a = m.vec<std::int32_t>(base + "/pair_tag_a");
  const long long pairs = static_cast<long long>(c.pair_tag_a.size());
  c.pair_tag_b = m.vec<std::int32_t>(base + "/pair_tag_b", pairs);
  c.pair_history = m.vec<double>(base + "/pair_history", 3 * pairs);
  c.exit_tag = m.vec<std::int32_t>(base + "/exit_tag");
  c.exit_time_s = m.vec<double>(base + "/exit_time_s", static_cast<long long>(c.exit_tag.size()));
  return c;
}

std::optional<WavesRecord> StoreReader::read_waves(const std::string& group) const {
  h5::silence_errors();
  const Impl& m = *impl_;
  if (!h5::exists(m.file.get(), group.c_str())) return std::nullopt;
  WavesRecord out;
  Handle g = m.open_group(group.c_str(), "a group of wave results");
  WaveSummaryRecord& s = out.summary;
  for (Attribute& a : h5::read_attributes(g.get())) {
    a.key = json_wave_name(a.key);
    const std::optional<AttributeValue> v = a.value;
    if (a.key == "speed_m_per_s") s.speed_m_per_s = number_or(v, s.speed_m_per_s);
    else if (a.key == "speed_err_m_per_s") s.speed_err_m_per_s = number_or(v, s.speed_err_m_per_s);
    else if (a.key == "frequency_hz") s.frequency_hz = number_or(v, s.frequency_hz);
    else if (a.key == "frequency_err_hz") s.frequency_err_hz = number_or(v, s.frequency_err_hz);
    else if (a.key == "wavelength_m") s.wavelength_m = number_or(v, s.wavelength_m);
    else if (a.key == "wavelength_err_m") s.wavelength_err_m = number_or(v, s.wavelength_err_m);
    else if (a.key != "front_count") s.extra.push_back(std::move(a));
  }
  out.fronts = m.front_columns(group + "/fronts");
  return out;
}

std::optional<std::vector<WaveFrontRecord>> StoreReader::read_frame_fronts(std::int64_t index) const {
  h5::silence_errors();
  const Impl& m = *impl_;
  for (const auto& [i, link] : m.frame_links())
    if (i == index) {
      const std::string p = std::string(layout::kFrames) + "/" + link + "/live_fronts";
      if (!h5::exists(m.file.get(), p.c_str())) return std::nullopt;  // written before frames kept them
      return m.front_columns(p);
    }
  return std::nullopt;
}

}  // namespace silo::store
