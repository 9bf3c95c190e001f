#include "app/store/store_writer.h"

#include <algorithm>
#include <cstdio>
#include <optional>
#include <string>
#include <type_traits>

#include "app/store/dataset_notes.h"
#include "app/store/h5_util.h"
#include "app/store/layout.h"
#include "app/store/store_cut_back.h"

namespace silo::store {

namespace {

using h5::check;
using h5::Handle;

// An extendible dataset of rank 1 ([rows]) or 2 ([rows x columns]) grown by appending rows.
struct Extendible {
  Handle dataset;
  hsize_t rows = 0;     // current length of the first dimension
  hsize_t columns = 1;  // fixed second dimension (1 for rank 1)
  int rank = 1;

  // Create `path` with shape [0] or [0 x columns], unlimited rows, chunked by `chunk_rows`,
  // shuffle + deflate if level >= 1 (chunked storage is required for an unlimited dimension anyway).
  static Extendible create(hid_t file, const std::string& path, hid_t file_type, int rank, hsize_t columns,
                           hsize_t chunk_rows, int deflate_level) {
    Extendible e;
    e.rank = rank;
    e.columns = columns;
    const hsize_t dims[2] = {0, columns};
    const hsize_t max_dims[2] = {H5S_UNLIMITED, columns};
    const hsize_t chunk[2] = {std::max<hsize_t>(1, chunk_rows), columns};
    Handle space = check(H5Screate_simple(rank, dims, max_dims), "H5Screate_simple " + path);
    Handle dcpl = check(H5Pcreate(H5P_DATASET_CREATE), "H5Pcreate");
    check(H5Pset_chunk(dcpl.get(), rank, chunk), "H5Pset_chunk " + path);
    // A checksum per chunk (HDF5's Fletcher32 filter, verified on every read): a flipped bit is a read
    // error naming the dataset, not a silently different number.
    check(H5Pset_fletcher32(dcpl.get()), "H5Pset_fletcher32 " + path);
    if (deflate_level >= 1) {
      check(H5Pset_shuffle(dcpl.get()), "H5Pset_shuffle");
      check(H5Pset_deflate(dcpl.get(), static_cast<unsigned>(deflate_level)), "H5Pset_deflate");
    }
    e.dataset = check(H5Dcreate2(file, path.c_str(), file_type, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
                      "cannot create dataset " + path);
    return e;
  }

  // Open an existing extendible dataset; StoreError if its first dimension cannot grow.
  static Extendible open(hid_t file, const std::string& file_name, const std::string& path, int rank) {
    Extendible e;
    e.rank = rank;
    e.dataset = h5::open_dataset(file, file_name, path, rank, "an extendible dataset written by silo");
    Handle space = check(H5Dget_space(e.dataset.get()), "H5Dget_space " + path);
    hsize_t dims[2] = {0, 1}, max_dims[2] = {0, 1};
    H5Sget_simple_extent_dims(space.get(), dims, max_dims);
    if (max_dims[0] != H5S_UNLIMITED)
      throw StoreError("'" + file_name + "': dataset '" + path + "' cannot grow (expected an unlimited first dimension)");
    e.rows = dims[0];
    e.columns = rank == 2 ? dims[1] : 1;
    return e;
  }

  // Cut the dataset back to its first `n` rows.
  void truncate(hsize_t n, const std::string& file_name, const std::string& path) {
    if (n > rows)
      throw StoreError("'" + file_name + "': dataset '" + path + "' has " + std::to_string(rows) +
                       " rows, but the checkpoint expects at least " + std::to_string(n));
    const hsize_t dims[2] = {n, columns};
    check(H5Dset_extent(dataset.get(), dims), "cannot truncate " + path);
    rows = n;
  }

  // Append `n` rows of `columns` values each from `data` (in memory type `mem_type`).
  void append(hid_t mem_type, const void* data, hsize_t n, const std::string& path) {
    if (n == 0) return;
    const hsize_t new_dims[2] = {rows + n, columns};
    check(H5Dset_extent(dataset.get(), new_dims), "cannot extend " + path);
    Handle file_space = check(H5Dget_space(dataset.get()), "H5Dget_space " + path);
    const hsize_t start[2] = {rows, 0};
    const hsize_t count[2] = {n, columns};
    check(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr), "H5Sselect " + path);
    Handle mem_space = check(H5Screate_simple(rank, count, nullptr), "H5Screate_simple");
    check(H5Dwrite(dataset.get(), mem_type, mem_space.get(), file_space.get(), H5P_DEFAULT, data),
          "cannot append to " + path);
    rows += n;
  }
};

// Rows per chunk of an extendible 1D dataset (8-byte values: 32 KiB chunks). These are stored
// uncompressed: an unfiltered chunk has a fixed size, so growing the tail chunk rewrites it in place
// (old bytes unchanged) instead of reallocating it, which keeps them intact even if a flush is killed.
constexpr hsize_t kChunkRows1D = 4096;

std::string frame_name(std::int64_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "%s/%0*lld", layout::kFrames, layout::kFrameNameDigits,
                static_cast<long long>(index));
  return name;
}

void write_u64_attribute(hid_t object, const char* name, std::uint64_t value) {
  if (H5Aexists(object, name) > 0) check(H5Adelete(object, name), std::string("cannot replace attribute ") + name);
  Handle space = check(H5Screate(H5S_SCALAR), "H5Screate");
  Handle attr = check(H5Acreate2(object, name, H5T_STD_U64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                      std::string("cannot write attribute ") + name);
  check(H5Awrite(attr.get(), H5T_NATIVE_UINT64, &value), std::string("cannot write attribute ") + name);
}

void delete_if_exists(hid_t file, const std::string& path) {
  if (h5::exists(file, path)) check(H5Ldelete(file, path.c_str(), H5P_DEFAULT), "cannot delete " + path);
}

struct StagedCheckpoint {
  sim::Checkpoint state;
  std::int64_t spacetime_columns = 0, exits = 0, frames = 0;
};

struct StagedWaves {
  std::string group;  // /waves (the flow waves) or /waves_static (the opening front and static traces)
  std::vector<WaveFrontRecord> fronts;
  WaveSummaryRecord summary;
};

}  // namespace

// A table of fronts as parallel 1D datasets in group g: /waves/fronts (table Fronts, the final report,
// named as summary.json's fronts: death_time_s, death_height_m) or a frame's live_fronts (table
// LiveFronts: end_time_s, end_height_m, as the fronts have not ended). `id` is the dimension scale.
void write_front_columns(hid_t g, const std::vector<WaveFrontRecord>& fr, DatasetTable table) {
  const bool final_report = table == DatasetTable::Fronts;
  std::vector<Handle> columns;
  auto column = [&](const char* n, auto member) {
    using V = std::remove_cvref_t<decltype(fr[0].*member)>;
    std::vector<V> values;
    values.reserve(fr.size());
    for (const WaveFrontRecord& r : fr) values.push_back(r.*member);
    columns.push_back(h5::write_vector<V>(g, n, values, std::is_same_v<V, double> ? H5T_IEEE_F64LE : H5T_STD_I64LE, 0));
    describe_dataset(columns.back().get(), table, n);
  };
  column("id", &WaveFrontRecord::id);
  column("birth_time_s", &WaveFrontRecord::birth_time_s);
  column("birth_height_m", &WaveFrontRecord::birth_height_m);
  column("speed_m_per_s", &WaveFrontRecord::speed_m_per_s);
  column("speed_err_m_per_s", &WaveFrontRecord::speed_err_m_per_s);
  column(final_report ? "death_time_s" : "end_time_s", &WaveFrontRecord::end_time_s);
  column(final_report ? "death_height_m" : "end_height_m", &WaveFrontRecord::end_height_m);
  column("amplitude_m_per_s", &WaveFrontRecord::amplitude_m_per_s);
  column("polarity", &WaveFrontRecord::polarity);
  column("n_points", &WaveFrontRecord::n_points);
  column("kind", &WaveFrontRecord::kind);
  h5::make_dimension_scale(columns[0].get(), "id");
  for (std::size_t k = 1; k < columns.size(); ++k) h5::attach_dimension_scale(columns[k].get(), columns[0].get(), 0);
}

struct StoreWriter::Impl {
  std::filesystem::path path;
  std::string name;  // path as text, for messages
  StoreOptions options;
  Handle file;

  // Spacetime.
  std::vector<double> heights;  // fixed by the first append
  bool heights_known = false;
  bool has_phi = false;
  std::optional<Extendible> vy, phi, time;
  std::vector<double> staged_time, staged_vy, staged_phi;
  std::int64_t columns_total = 0, columns_flushed = 0;

  // Discharge.
  std::optional<Extendible> exit_time, exit_count, exit_tag;
  std::vector<double> staged_exit_time;
  std::vector<std::int32_t> staged_exit_tag;
  std::int64_t exits_total = 0, exits_flushed = 0;

  // Frames, waves, checkpoint.
  std::vector<sim::Snapshot> staged_frames;
  std::vector<std::vector<WaveFrontRecord>> staged_frame_fronts;  // each staged frame's live fronts
  std::int64_t frames_total = 0, frames_flushed = 0;
  std::vector<StagedWaves> staged_waves;  // one per wave group
  std::optional<StagedCheckpoint> staged_checkpoint;

  void require_open() const {
    if (!file) throw StoreError("'" + name + "': the store writer is closed");
  }

  hid_t spacetime_type() const { return options.spacetime_float32 ? H5T_IEEE_F32LE : H5T_IEEE_F64LE; }
  hid_t frame_type() const { return options.frames_float32 ? H5T_IEEE_F32LE : H5T_IEEE_F64LE; }

  void flush_spacetime() {
    if (!heights_known) return;
    const hid_t f = file.get();
    if (!vy) {
      h5::ensure_group(f, layout::kSpacetime);
      const hsize_t h = heights.size();
      const std::size_t element = options.spacetime_float32 ? 4 : 8;
      const hsize_t chunk_rows = std::max<std::size_t>(1, options.spacetime_chunk_bytes / (element * h));
      Handle height = h5::write_vector<double>(f, layout::kSpacetimeHeight, heights, H5T_IEEE_F64LE, 0);
      vy = Extendible::create(f, layout::kSpacetimeVy, spacetime_type(), 2, h, chunk_rows, options.deflate_level);
      if (has_phi)
        phi = Extendible::create(f, layout::kSpacetimePhi, spacetime_type(), 2, h, chunk_rows, options.deflate_level);
      time = Extendible::create(f, layout::kSpacetimeTime, H5T_IEEE_F64LE, 1, 1, kChunkRows1D, 0);
      // time and height are the dimension scales of vy and phi (xarray: dims (time, height) with
      // coordinates). The attachments are attributes written once, here, in the same flush as the
      // datasets; appends and resume's cut-back only change extents, which leaves them valid.
      describe_dataset(height.get(), DatasetTable::Spacetime, "height");
      describe_dataset(time->dataset.get(), DatasetTable::Spacetime, "time");
      h5::make_dimension_scale(time->dataset.get(), "time");
      h5::make_dimension_scale(height.get(), "height");
      for (Extendible* field : {&*vy, phi ? &*phi : nullptr}) {
        if (!field) continue;
        describe_dataset(field->dataset.get(), DatasetTable::Spacetime, field == &*vy ? "vy" : "phi");
        h5::attach_dimension_scale(field->dataset.get(), time->dataset.get(), 0);
        h5::attach_dimension_scale(field->dataset.get(), height.get(), 1);
      }
    }
    const hsize_t n = staged_time.size();
    vy->append(H5T_NATIVE_DOUBLE, staged_vy.data(), n, layout::kSpacetimeVy);
    if (phi) phi->append(H5T_NATIVE_DOUBLE, staged_phi.data(), n, layout::kSpacetimePhi);
    time->append(H5T_NATIVE_DOUBLE, staged_time.data(), n, layout::kSpacetimeTime);
    columns_flushed += static_cast<std::int64_t>(n);
    staged_time.clear();
    staged_vy.clear();
    staged_phi.clear();
  }

  void flush_exits() {
    if (staged_exit_time.empty() && exit_time) return;
    const hid_t f = file.get();
    if (!exit_time) {
      h5::ensure_group(f, layout::kDischarge);
      exit_time = Extendible::create(f, layout::kDischargeTime, H5T_IEEE_F64LE, 1, 1, kChunkRows1D, 0);
      exit_count = Extendible::create(f, layout::kDischargeCount, H5T_STD_I64LE, 1, 1, kChunkRows1D, 0);
      exit_tag = Extendible::create(f, layout::kDischargeTag, H5T_STD_I32LE, 1, 1, kChunkRows1D, 0);
      describe_dataset(exit_time->dataset.get(), DatasetTable::Discharge, "time");
      describe_dataset(exit_count->dataset.get(), DatasetTable::Discharge, "count");
      describe_dataset(exit_tag->dataset.get(), DatasetTable::Discharge, "tag");
      h5::make_dimension_scale(exit_time->dataset.get(), "time");
      h5::attach_dimension_scale(exit_count->dataset.get(), exit_time->dataset.get(), 0);
      h5::attach_dimension_scale(exit_tag->dataset.get(), exit_time->dataset.get(), 0);
    }
    const hsize_t n = staged_exit_time.size();
    // count[k] = number of exits up to and including exit k (the running total N(t) at time[k]).
    std::vector<std::int64_t> count(n);
    for (hsize_t k = 0; k < n; ++k) count[k] = exits_flushed + static_cast<std::int64_t>(k) + 1;
    exit_time->append(H5T_NATIVE_DOUBLE, staged_exit_time.data(), n, layout::kDischargeTime);
    exit_count->append(H5T_NATIVE_INT64, count.data(), n, layout::kDischargeCount);
    exit_tag->append(H5T_NATIVE_INT32, staged_exit_tag.data(), n, layout::kDischargeTag);
    exits_flushed += static_cast<std::int64_t>(n);
    staged_exit_time.clear();
    staged_exit_tag.clear();
  }

  void flush_frames() {
    if (staged_frames.empty()) return;
    const hid_t f = file.get();
    h5::ensure_group(f, layout::kFrames);
    const int level = options.frame_deflate_level;
    for (std::size_t k = 0; k < staged_frames.size(); ++k) {
      const sim::Snapshot& s = staged_frames[k];
      const std::string group_path = frame_name(frames_flushed);
      Handle g = check(H5Gcreate2(f, group_path.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                       "cannot create group " + group_path);
      h5::write_attribute(g.get(), {"time_s", s.time_s});
      h5::write_attribute(g.get(), {"step", s.step});
      h5::write_attribute(g.get(), {"outlet_open", std::int64_t{s.outlet_open ? 1 : 0}});
      h5::write_attribute(g.get(), {"discharged", s.discharged});
      // The particle dimension is the tag: the dimension scale of every per-particle field.
      Handle tag = h5::write_vector<std::int32_t>(g.get(), "tag", s.tag, H5T_STD_I32LE, level);
      describe_dataset(tag.get(), DatasetTable::Frame, "tag");
      h5::make_dimension_scale(tag.get(), "tag");
      const hid_t t = frame_type();
      auto field = [&](const char* field_name, const std::vector<double>& values) {
        Handle d = h5::write_vector<double>(g.get(), field_name, values, t, level);
        describe_dataset(d.get(), DatasetTable::Frame, field_name);
        h5::attach_dimension_scale(d.get(), tag.get(), 0);
      };
      field("x", s.x);
      field("y", s.y);
      field("z", s.z);
      field("vx", s.vx);
      field("vy", s.vy);
      field("vz", s.vz);
      field("radius", s.radius);
      // The fronts live at this frame, so that silo render draws the marks the run drew.
      Handle lf = check(H5Gcreate2(g.get(), "live_fronts", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                        "cannot create group " + group_path + "/live_fronts");
      write_front_columns(lf.get(), staged_frame_fronts[k], DatasetTable::LiveFronts);
      ++frames_flushed;
    }
    staged_frames.clear();
    staged_frame_fronts.clear();
  }

  void flush_waves() {
    for (const StagedWaves& w : staged_waves) flush_wave_group(w);
    staged_waves.clear();
  }

  void flush_wave_group(const StagedWaves& staged) {
    const hid_t f = file.get();
    Handle waves = h5::ensure_group(f, staged.group.c_str());
    const std::string fronts_path = staged.group + "/fronts";
    delete_if_exists(f, fronts_path);
    Handle g = check(H5Gcreate2(f, fronts_path.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                     "cannot create group " + fronts_path);
    write_front_columns(g.get(), staged.fronts, DatasetTable::Fronts);
    const WaveSummaryRecord& s = staged.summary;
    // Replace every attribute of /waves, so stale extras from an earlier call do not linger.
    for (const Attribute& old : h5::read_attributes(waves.get())) H5Adelete(waves.get(), old.key.c_str());
    h5::write_attribute(waves.get(), {"front_count", static_cast<std::int64_t>(staged.fronts.size())});
    h5::write_attribute(waves.get(), {"speed_m_per_s", s.speed_m_per_s});
    h5::write_attribute(waves.get(), {"speed_err_m_per_s", s.speed_err_m_per_s});
    h5::write_attribute(waves.get(), {"frequency_hz", s.frequency_hz});
    h5::write_attribute(waves.get(), {"frequency_err_hz", s.frequency_err_hz});
    h5::write_attribute(waves.get(), {"wavelength_m", s.wavelength_m});
    h5::write_attribute(waves.get(), {"wavelength_err_m", s.wavelength_err_m});
    for (const Attribute& a : s.extra) h5::write_attribute(waves.get(), a);
  }

  void flush_checkpoint() {
    if (!staged_checkpoint) return;
    const hid_t f = file.get();
    // Write the new checkpoint beside the current one, then rename: current -> previous, new -> current.
    // The previous one is deleted only at the next checkpoint (or by close()), so a kill anywhere in
    // here leaves at least one whole checkpoint on disk, and every checkpoint on disk names only
    // appends that an earlier H5Fflush completed (flush()). store_cut_back.cpp picks the newest whole one.
    const std::string fresh = layout::kCheckpointNew;
    delete_if_exists(f, fresh);
    delete_if_exists(f, layout::kCheckpointPrevious);
    Handle g = check(H5Gcreate2(f, fresh.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "cannot create " + fresh);
    const StagedCheckpoint& sc = *staged_checkpoint;
    const sim::Checkpoint& c = sc.state;
    h5::write_attribute(g.get(), {"step", c.step});
    h5::write_attribute(g.get(), {"time_s", c.time_s});
    h5::write_attribute(g.get(), {"outlet_open", std::int64_t{c.outlet_open ? 1 : 0}});
    write_u64_attribute(g.get(), "rng_state", c.rng_state);
    h5::write_attribute(g.get(), {"spacetime_columns", sc.spacetime_columns});
    h5::write_attribute(g.get(), {"exits", sc.exits});
    h5::write_attribute(g.get(), {"frames", sc.frames});
    // The walls the wall_history slots belong to (sim/walls/wall_list.h); absent = the flat silo's five.
    if (!c.wall_ids.empty()) {
      std::string ids;
      for (const std::string& id : c.wall_ids) ids += (ids.empty() ? "" : ",") + id;
      h5::write_fixed_string_attribute(g.get(), "wall_ids", ids);
    }
    const int level = options.checkpoint_deflate_level;
    auto ints = [&](const char* n, const std::vector<std::int32_t>& v) {
      describe_dataset(h5::write_vector<std::int32_t>(g.get(), n, v, H5T_STD_I32LE, level).get(), DatasetTable::Checkpoint, n);
    };
    auto reals = [&](const char* n, const std::vector<double>& v) {
      describe_dataset(h5::write_vector<double>(g.get(), n, v, H5T_IEEE_F64LE, level).get(), DatasetTable::Checkpoint, n);
    };
    ints("tag", c.tag);
    for (const sim::CheckpointParticleField& field : sim::kCheckpointParticleFields) reals(field.name, c.*field.member);
    reals("wall_history", c.wall_history);
    ints("pair_tag_a", c.pair_tag_a);
    ints("pair_tag_b", c.pair_tag_b);
    reals("pair_history", c.pair_history);
    ints("exit_tag", c.exit_tag);
    reals("exit_time_s", c.exit_time_s);
    g.reset();
    if (h5::exists(f, layout::kCheckpoint))
      check(H5Lmove(f, layout::kCheckpoint, f, layout::kCheckpointPrevious, H5P_DEFAULT, H5P_DEFAULT),
            std::string("cannot rename ") + layout::kCheckpoint + " to " + layout::kCheckpointPrevious);
    check(H5Lmove(f, fresh.c_str(), f, layout::kCheckpoint, H5P_DEFAULT, H5P_DEFAULT),
          "cannot rename " + fresh + " to " + layout::kCheckpoint);
    staged_checkpoint.reset();
  }

  // The memory backstop: flush once too much is staged.
  void maybe_flush(std::size_t staged) {
    if (options.auto_flush_bytes > 0 && staged > options.auto_flush_bytes) flush();
  }

  void flush() {
    h5::silence_errors();
    require_open();
    try {
      // Two phases. HDF5 writes the metadata of one H5Fflush in no particular order, so a checkpoint
      // flushed together with the appends it counts could reach the disk before them (a kill then
      // left a checkpoint naming a frame that was not there). So the appends are flushed first, and
      // only then the checkpoint that counts them (see flush_checkpoint).
      flush_spacetime();
      flush_exits();
      flush_frames();
      flush_waves();
      if (staged_checkpoint) check(H5Fflush(file.get(), H5F_SCOPE_GLOBAL), "H5Fflush failed");
      flush_checkpoint();
      check(H5Fflush(file.get(), H5F_SCOPE_GLOBAL), "H5Fflush failed");
    } catch (const StoreError& e) {
      throw StoreError("'" + name + "': flush: " + e.what());  // name the file in every failure
    }
  }
};

StoreWriter::StoreWriter(const std::filesystem::path& path, const std::vector<Attribute>& scene, StoreOptions options)
    : impl_(std::make_unique<Impl>()) {
  h5::silence_errors();
  Impl& m = *impl_;
  m.path = path;
  m.name = path.string();
  m.options = options;
  if (!options.overwrite && std::filesystem::exists(path))
    throw StoreError("cannot create '" + m.name + "': the file exists (and overwrite is off)");
  m.file = check(H5Fcreate(m.name.c_str(), options.overwrite ? H5F_ACC_TRUNC : H5F_ACC_EXCL, H5P_DEFAULT, H5P_DEFAULT),
                 "cannot create '" + m.name + "'");
  h5::write_attribute(m.file.get(), {layout::kFormatAttribute, std::string(layout::kFormatValue)});
  if (!options.writer.empty()) h5::write_attribute(m.file.get(), {"silo_version", options.writer});
  Handle scene_group = h5::ensure_group(m.file.get(), layout::kScene);
  for (const Attribute& a : scene) h5::write_attribute(scene_group.get(), a);
  scene_group.reset();
  m.flush();
}

StoreWriter::StoreWriter(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

StoreWriter StoreWriter::resume(const std::filesystem::path& path, StoreOptions options) {
  (void)cut_back_to_checkpoint(path);
  return reopen(path, options);
}

StoreWriter StoreWriter::reopen(const std::filesystem::path& path, StoreOptions options) {
  h5::silence_errors();
  auto impl = std::make_unique<Impl>();
  Impl& m = *impl;
  m.path = path;
  m.name = path.string();
  m.options = options;
  const std::string where = "cannot resume '" + m.name + "'";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw StoreError(where + ": no such file");
  if (H5Fis_hdf5(m.name.c_str()) <= 0) {
    h5::last_error();
    throw StoreError(where + ": not an HDF5 file");
  }
  m.file = check(H5Fopen(m.name.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), where);
  const hid_t f = m.file.get();
  if (!h5::exists(f, layout::kCheckpoint)) throw StoreError(where + ": it has no /checkpoint");
  std::int64_t counts[3] = {0, 0, 0};
  {
    Handle g = check(H5Gopen2(f, layout::kCheckpoint, H5P_DEFAULT), where + ": cannot open /checkpoint");
    const char* names[3] = {"spacetime_columns", "exits", "frames"};
    for (int i = 0; i < 3; ++i) {
      const std::optional<AttributeValue> v = h5::read_attribute(g.get(), names[i]);
      if (!v || !std::holds_alternative<std::int64_t>(*v))
        throw StoreError(where + ": /checkpoint lacks the int64 attribute '" + names[i] + "'");
      counts[i] = std::get<std::int64_t>(*v);
    }
  }
  const auto [columns, exits, frames] = counts;
  // Spacetime: cut back to the checkpoint's column count (the datasets exist once a column was flushed).
  if (h5::exists(f, layout::kSpacetimeVy)) {
    m.vy = Extendible::open(f, m.name, layout::kSpacetimeVy, 2);
    m.time = Extendible::open(f, m.name, layout::kSpacetimeTime, 1);
    if (h5::exists(f, layout::kSpacetimePhi)) m.phi = Extendible::open(f, m.name, layout::kSpacetimePhi, 2);
    m.heights = h5::read_vector<double>(f, m.name, layout::kSpacetimeHeight, static_cast<long long>(m.vy->columns));
    m.heights_known = true;
    m.has_phi = m.phi.has_value();
    m.vy->truncate(columns, m.name, layout::kSpacetimeVy);
    m.time->truncate(columns, m.name, layout::kSpacetimeTime);
    if (m.phi) m.phi->truncate(columns, m.name, layout::kSpacetimePhi);
  } else if (columns > 0) {
    throw StoreError(where + ": the checkpoint expects " + std::to_string(columns) +
                     " spacetime columns but there is no " + layout::kSpacetimeVy);
  }
  m.columns_total = m.columns_flushed = columns;
  if (h5::exists(f, layout::kDischargeTime)) {
    m.exit_time = Extendible::open(f, m.name, layout::kDischargeTime, 1);
    m.exit_count = Extendible::open(f, m.name, layout::kDischargeCount, 1);
    m.exit_tag = Extendible::open(f, m.name, layout::kDischargeTag, 1);
    m.exit_time->truncate(exits, m.name, layout::kDischargeTime);
    m.exit_count->truncate(exits, m.name, layout::kDischargeCount);
    m.exit_tag->truncate(exits, m.name, layout::kDischargeTag);
  } else if (exits > 0) {
    throw StoreError(where + ": the checkpoint expects " + std::to_string(exits) + " exits but there is no " +
                     layout::kDischargeTime);
  }
  m.exits_total = m.exits_flushed = exits;
  // Frames after the checkpoint belong to the abandoned continuation: delete them.
  for (std::int64_t i = frames;; ++i) {
    const std::string p = frame_name(i);
    if (!h5::exists(f, p)) break;
    check(H5Ldelete(f, p.c_str(), H5P_DEFAULT), "cannot delete " + p);
  }
  if (frames > 0 && !h5::exists(f, frame_name(frames - 1)))
    throw StoreError(where + ": the checkpoint expects " + std::to_string(frames) + " frames but " +
                     frame_name(frames - 1) + " is missing");
  m.frames_total = m.frames_flushed = frames;
  m.flush();
  return StoreWriter(std::move(impl));
}

StoreWriter::~StoreWriter() {
  if (!impl_) return;
  try {
    close();
  } catch (...) {
    // A destructor must not throw; close() explicitly to see the error.
  }
}

StoreWriter::StoreWriter(StoreWriter&&) noexcept = default;
StoreWriter& StoreWriter::operator=(StoreWriter&&) noexcept = default;

void StoreWriter::append_spacetime_columns(std::span<const double> time_s, std::span<const double> height_m,
                                           std::span<const double> vy_m_per_s, std::span<const double> phi) {
  Impl& m = *impl_;
  m.require_open();
  const std::string where = "'" + m.name + "': append_spacetime_columns: ";
  // Validate everything before changing any state, so a refused call leaves the writer as it was.
  const bool first = !m.heights_known;
  if (first && height_m.empty()) throw StoreError(where + "the first call must give the bin heights");
  if (!first && !height_m.empty() &&
      !std::equal(height_m.begin(), height_m.end(), m.heights.begin(), m.heights.end()))
    throw StoreError(where + "the bin heights changed (they are fixed by the first call)");
  const bool has_phi = first ? !phi.empty() : m.has_phi;
  const std::size_t n = time_s.size(), h = first ? height_m.size() : m.heights.size();
  if (vy_m_per_s.size() != n * h)
    throw StoreError(where + "vy has " + std::to_string(vy_m_per_s.size()) + " values, expected " +
                     std::to_string(n) + " columns x " + std::to_string(h) + " heights = " + std::to_string(n * h));
  const std::size_t expected_phi = has_phi ? n * h : 0;
  if (phi.size() != expected_phi)
    throw StoreError(where + "phi has " + std::to_string(phi.size()) + " values, expected " +
                     std::to_string(expected_phi) + (has_phi ? "" : " (the first call gave no phi)"));
  if (first) {
    m.heights.assign(height_m.begin(), height_m.end());
    m.heights_known = true;
    m.has_phi = has_phi;
  }
  m.staged_time.insert(m.staged_time.end(), time_s.begin(), time_s.end());
  m.staged_vy.insert(m.staged_vy.end(), vy_m_per_s.begin(), vy_m_per_s.end());
  m.staged_phi.insert(m.staged_phi.end(), phi.begin(), phi.end());
  m.columns_total += static_cast<std::int64_t>(n);
  m.maybe_flush(staged_bytes());
}

void StoreWriter::append_exits(std::span<const std::int32_t> tag, std::span<const double> time_s) {
  Impl& m = *impl_;
  m.require_open();
  if (tag.size() != time_s.size())
    throw StoreError("'" + m.name + "': append_exits: " + std::to_string(tag.size()) + " tags but " +
                     std::to_string(time_s.size()) + " times");
  m.staged_exit_tag.insert(m.staged_exit_tag.end(), tag.begin(), tag.end());
  m.staged_exit_time.insert(m.staged_exit_time.end(), time_s.begin(), time_s.end());
  m.exits_total += static_cast<std::int64_t>(tag.size());
  m.maybe_flush(staged_bytes());
}

std::int64_t StoreWriter::write_frame(const sim::Snapshot& snapshot, std::span<const WaveFrontRecord> live_fronts) {
  Impl& m = *impl_;
  m.require_open();
  const std::size_t n = snapshot.tag.size();
  for (const std::vector<double>* v : {&snapshot.x, &snapshot.y, &snapshot.z, &snapshot.vx, &snapshot.vy, &snapshot.vz,
                                       &snapshot.radius})
    if (v->size() != n)
      throw StoreError("'" + m.name + "': write_frame: a snapshot array has " + std::to_string(v->size()) +
                       " entries but there are " + std::to_string(n) + " tags");
  m.staged_frames.push_back(snapshot);
  m.staged_frame_fronts.emplace_back(live_fronts.begin(), live_fronts.end());
  const std::int64_t index = m.frames_total++;
  m.maybe_flush(staged_bytes());
  return index;
}

void StoreWriter::write_checkpoint(const sim::Checkpoint& checkpoint) {
  Impl& m = *impl_;
  m.require_open();
  m.staged_checkpoint = StagedCheckpoint{checkpoint, m.columns_total, m.exits_total, m.frames_total};
  m.maybe_flush(staged_bytes());
}

void StoreWriter::write_waves(std::span<const WaveFrontRecord> fronts, const WaveSummaryRecord& summary,
                              const std::string& group) {
  Impl& m = *impl_;
  m.require_open();
  std::erase_if(m.staged_waves, [&](const StagedWaves& w) { return w.group == group; });
  m.staged_waves.push_back(StagedWaves{group, {fronts.begin(), fronts.end()}, summary});
}

void StoreWriter::flush() { impl_->flush(); }

void StoreWriter::close() {
  Impl& m = *impl_;
  if (!m.file) return;
  h5::silence_errors();
  m.flush();
  // A finished file keeps one checkpoint (the final state, for a resume that extends the run).
  delete_if_exists(m.file.get(), layout::kCheckpointPrevious);
  m.vy.reset();
  m.phi.reset();
  m.time.reset();
  m.exit_time.reset();
  m.exit_count.reset();
  m.exit_tag.reset();
  const hid_t id = m.file.release();
  check(H5Fclose(id), "'" + m.name + "': cannot close");
}

bool StoreWriter::is_open() const { return static_cast<bool>(impl_->file); }
const std::filesystem::path& StoreWriter::path() const { return impl_->path; }
std::int64_t StoreWriter::spacetime_columns() const { return impl_->columns_total; }
std::int64_t StoreWriter::flushed_spacetime_columns() const { return impl_->columns_flushed; }
std::int64_t StoreWriter::exits() const { return impl_->exits_total; }
std::int64_t StoreWriter::frames() const { return impl_->frames_total; }

std::size_t StoreWriter::staged_bytes() const {
  const Impl& m = *impl_;
  std::size_t bytes = 8 * (m.staged_time.size() + m.staged_vy.size() + m.staged_phi.size() + m.staged_exit_time.size()) +
                      4 * m.staged_exit_tag.size();
  for (const sim::Snapshot& s : m.staged_frames) bytes += s.tag.size() * (4 + 7 * 8);
  if (m.staged_checkpoint) {
    const sim::Checkpoint& c = m.staged_checkpoint->state;
    bytes += c.tag.size() * (4 + 17 * 8) + 8 * (c.wall_history.size() + c.pair_history.size() + c.exit_time_s.size()) +
             4 * (c.pair_tag_a.size() + c.pair_tag_b.size() + c.exit_tag.size());
  }
  return bytes;
}

}  // namespace silo::store
