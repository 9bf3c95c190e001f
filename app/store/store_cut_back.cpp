#include "app/store/store_cut_back.h"

#include <hdf5.h>

#include <optional>

#include "app/store/h5_util.h"
#include "app/store/layout.h"
#include "app/store/store_error.h"
#include "app/store/store_reader.h"
#include "app/store/store_writer.h"

namespace silo::store {

namespace {

using h5::check;
using h5::Handle;

struct Counts {
  std::int64_t columns = 0, exits = 0, frames = 0;
};

// The counts a checkpoint group records, or nullopt (with *why set) if the group is not whole.
std::optional<Counts> whole_checkpoint(const StoreReader& reader, const std::string& group, std::string* why) {
  try {
    (void)reader.read_checkpoint(group);  // every dataset, each checked by its checksum
    Counts c;
    const std::vector<Attribute> attributes = reader.read_checkpoint_attributes(group);
    for (auto [key, out] : {std::pair{"spacetime_columns", &c.columns}, {"exits", &c.exits}, {"frames", &c.frames}}) {
      const AttributeValue* v = find_attribute(attributes, key);
      if (!v || !std::holds_alternative<std::int64_t>(*v) || std::get<std::int64_t>(*v) < 0)
        throw StoreError(group + " lacks the count '" + key + "'");
      *out = std::get<std::int64_t>(*v);
    }
    return c;
  } catch (const StoreError& e) {
    *why += std::string(why->empty() ? "" : "; ") + group + ": " + e.what();
    return std::nullopt;
  }
}

// h5::read_counted_rows on dataset `path` of `file`.
template <class T>
std::vector<T> counted_rows(hid_t file, const std::string& path, hsize_t n, std::vector<std::string>& notes) {
  Handle d = check(H5Dopen2(file, path.c_str(), H5P_DEFAULT), "cannot open " + path);
  return h5::read_counted_rows<T>(d.get(), path, n, notes);
}

void copy_attributes(hid_t from, hid_t to) {
  for (const Attribute& a : h5::read_attributes(from)) h5::write_attribute(to, a);
}

bool stored_as_float32(hid_t file, const char* path) {
  if (!h5::exists(file, path)) return false;
  Handle d = check(H5Dopen2(file, path, H5P_DEFAULT), std::string("cannot open ") + path);
  Handle type = check(H5Dget_type(d.get()), "H5Dget_type");
  return H5Tget_size(type.get()) == 4;
}

// Write `out` holding what `in` held at its checkpoint `group` with `counts`, by replaying it into a
// new StoreWriter (so that the layout, the notes and the dimension scales are the writer's own; H5Ocopy
// between files would leave the scales' object references pointing into the old file). Returns the
// frames kept: fewer than counted if the kill lost some (see below).
std::int64_t write_cut_back(const std::filesystem::path& in, const std::filesystem::path& out, const std::string& group,
                            const Counts& counts, std::vector<std::string>& notes) {
  const StoreReader reader(in);
  Handle old_file = check(H5Fopen(in.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), "cannot open");
  const hid_t f = old_file.get();
  StoreOptions options;
  if (const std::optional<AttributeValue> v = h5::read_attribute(f, "silo_version"))
    if (const std::string* text = std::get_if<std::string>(&*v)) options.writer = *text;
  options.spacetime_float32 = stored_as_float32(f, layout::kSpacetimeVy);
  options.frames_float32 = stored_as_float32(f, "/frames/000000/x");
  std::int64_t frames_kept = 0;
  {
    StoreWriter w(out, {}, options);
    if (counts.columns > 0) {
      if (!h5::exists(f, layout::kSpacetimeVy))
        throw StoreError("the checkpoint counts " + std::to_string(counts.columns) +
                         " spacetime columns but there is no " + layout::kSpacetimeVy);
      const auto n = static_cast<hsize_t>(counts.columns);
      const std::vector<double> heights = h5::read_vector<double>(f, in.string(), layout::kSpacetimeHeight);
      const std::vector<double> time = counted_rows<double>(f, layout::kSpacetimeTime, n, notes);
      const std::vector<double> vy = counted_rows<double>(f, layout::kSpacetimeVy, n, notes);
      const std::vector<double> phi = h5::exists(f, layout::kSpacetimePhi)
                                          ? counted_rows<double>(f, layout::kSpacetimePhi, n, notes)
                                          : std::vector<double>{};
      w.append_spacetime_columns(time, heights, vy, phi);
    }
    if (counts.exits > 0) {
      const auto n = static_cast<hsize_t>(counts.exits);
      w.append_exits(counted_rows<std::int32_t>(f, layout::kDischargeTag, n, notes),
                     counted_rows<double>(f, layout::kDischargeTime, n, notes));
    }
    w.flush();
    // Frames: a kill can cut the update of /frames' index (a symbol-table node split, in 1.10's
    // old-style groups) and so lose the newest frames the checkpoint counts. The frames are pictures of
    // the state, not the state: the run continues after the frames left, and the new checkpoint counts them.
    for (; frames_kept < counts.frames; ++frames_kept) {
      try {
        const sim::Snapshot s = reader.read_frame(frames_kept);
        const std::vector<WaveFrontRecord> fronts = reader.read_frame_fronts(frames_kept).value_or(std::vector<WaveFrontRecord>{});
        w.write_frame(s, fronts);
      } catch (const StoreError& e) {
        notes.push_back("frames " + std::to_string(frames_kept) + "-" + std::to_string(counts.frames - 1) + " of the " +
                        std::to_string(counts.frames) + " the checkpoint counts were lost (" + e.what() +
                        "); the resumed run stores its frames after frame " + std::to_string(frames_kept - 1));
        break;
      }
      if (frames_kept % 16 == 15) w.flush();  // bounded memory for long runs
    }
    for (const char* waves : {layout::kWaves, layout::kWavesStatic}) {
      try {
        if (const std::optional<WavesRecord> r = reader.read_waves(waves)) w.write_waves(r->fronts, r->summary, waves);
      } catch (const StoreError& e) {
        notes.push_back(std::string(waves) + " was dropped (" + e.what() + "); the resumed run writes it again");
      }
    }
    w.write_checkpoint(reader.read_checkpoint(group));  // counts what w now holds
    w.close();
  }
  // The old file's root attributes (its layout version, silo-run-1 or -2, goes with its /scene) and its
  // /scene exactly as stored.
  Handle new_file = check(H5Fopen(out.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), "cannot reopen the new file");
  const hid_t g = new_file.get();
  {
    Handle from = check(H5Gopen2(f, "/", H5P_DEFAULT), "cannot open /");
    Handle to = check(H5Gopen2(g, "/", H5P_DEFAULT), "cannot open /");
    copy_attributes(from.get(), to.get());
  }
  check(H5Ldelete(g, layout::kScene, H5P_DEFAULT), "cannot replace /scene");
  check(H5Ocopy(f, layout::kScene, g, layout::kScene, H5P_DEFAULT, H5P_DEFAULT), "cannot copy /scene");
  check(H5Fflush(g, H5F_SCOPE_GLOBAL), "H5Fflush failed");
  return frames_kept;
}

}  // namespace

CutBackReport cut_back_to_checkpoint(const std::filesystem::path& path) {
  h5::silence_errors();
  const std::string where = "cannot resume '" + path.string() + "'";
  CutBackReport report;
  Counts counts;
  {
    const StoreReader reader(path);
    std::string why;
    for (const char* group : {layout::kCheckpoint, layout::kCheckpointNew, layout::kCheckpointPrevious}) {
      if (!reader.has_group(group)) continue;
      if (const std::optional<Counts> c = whole_checkpoint(reader, group, &why)) {
        report.checkpoint = group;
        counts = *c;
        break;
      }
    }
    if (report.checkpoint.empty())
      throw StoreError(where + ": " + (why.empty() ? std::string("it has no /checkpoint") : "no checkpoint is whole (" + why + ")"));
    if (report.checkpoint != layout::kCheckpoint)
      report.notes.push_back(std::string(layout::kCheckpoint) + " was not whole (the kill cut its replacement); " +
                             report.checkpoint + " was used (" + why + ")");
  }
  std::filesystem::path fresh = path;
  fresh += ".cut-back";
  std::error_code ec;
  std::filesystem::remove(fresh, ec);
  try {
    counts.frames = write_cut_back(path, fresh, report.checkpoint, counts, report.notes);
    std::filesystem::rename(fresh, path);
  } catch (const StoreError& e) {
    std::filesystem::remove(fresh, ec);
    throw StoreError(where + ": " + e.what());
  } catch (const std::filesystem::filesystem_error& e) {
    std::filesystem::remove(fresh, ec);
    throw StoreError(where + ": " + e.what());
  }
  report.spacetime_columns = counts.columns;
  report.exits = counts.exits;
  report.frames = counts.frames;
  return report;
}

}  // namespace silo::store
