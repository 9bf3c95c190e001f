// StoreReader: reads run.h5 files written by StoreWriter, and any HDF5 file that has the three
// spacetime datasets (/spacetime/vy [time x height], /spacetime/time [time], /spacetime/height [height]),
// whatever their numeric type, chunking or compression. Everything else is optional.
// Every failure throws StoreError naming the file, the dataset and what was expected.
// HDF5 (Debian's build is thread-safe) serialises calls; several readers may live in different threads.
#pragma once
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "app/store/attribute.h"
#include "app/store/layout.h"
#include "app/store/records.h"
#include "sim/checkpoint.h"
#include "sim/snapshot.h"

namespace silo::store {

/// A read-only view of an HDF5 run file.
class StoreReader {
 public:
  /// Open `path` read-only. Throws StoreError if it does not exist, is not HDF5, or cannot be opened.
  explicit StoreReader(const std::filesystem::path& path);
  ~StoreReader();
  StoreReader(StoreReader&&) noexcept;
  StoreReader& operator=(StoreReader&&) noexcept;
  StoreReader(const StoreReader&) = delete;
  StoreReader& operator=(const StoreReader&) = delete;

  /// The file.
  const std::filesystem::path& path() const;

  /// True if the root has attribute silo_format (written by StoreWriter).
  bool written_by_silo() const;
  /// The root attribute silo_format ("silo-run-2", "silo-run-1"), or "" for a foreign file.
  std::string format() const;
  /// True for silo-run-1 files, whose /scene text values are quoted TOML strings ("\"default\"") and
  /// lists TOML text ("[]"); the app decodes them (scene_from_store). Newer files store plain text and
  /// float64 arrays, as do foreign files.
  bool scene_text_is_quoted() const;

  /// True if the three spacetime datasets exist (shapes not checked).
  bool has_spacetime() const;
  /// /spacetime/{time,height,vy} and, if present, /spacetime/phi, converted to double.
  /// Throws StoreError if one is missing or the shapes disagree ([T x H], [T], [H]; phi like vy).
  SpacetimeData read_spacetime() const;
  /// Rows [first, first + count) of the spacetime record (fewer at its end), for reading a long record a
  /// piece at a time (the replay of `silo run --resume`). No recovery of damaged chunks: throws StoreError.
  SpacetimeData read_spacetime_rows(std::size_t first, std::size_t count) const;

  /// Attributes of /scene (numbers, strings, lists of numbers), by name; empty if there is no /scene.
  std::vector<Attribute> read_scene_attributes() const;

  /// /discharge/{tag,time,count}; empty records if the file has no /discharge.
  ExitRecords read_exits() const;

  /// Stored frames, by increasing index (groups of /frames whose names are not numbers are skipped).
  std::vector<FrameInfo> list_frames() const;
  /// /frames/<index> as a Snapshot. Throws StoreError if it is absent or inconsistent.
  sim::Snapshot read_frame(std::int64_t index) const;
  /// The fronts live at frame `index` (its live_fronts table); nullopt for files written before frames kept them.
  std::optional<std::vector<WaveFrontRecord>> read_frame_fronts(std::int64_t index) const;

  /// True if the file holds a checkpoint.
  bool has_checkpoint() const;
  /// True if the file holds a link `path` (e.g. layout::kCheckpointPrevious), every parent included.
  bool has_group(const std::string& path) const;
  /// /checkpoint (or another checkpoint group, e.g. layout::kCheckpointPrevious) as a sim::Checkpoint
  /// (bitwise as written). Throws StoreError if absent or inconsistent.
  sim::Checkpoint read_checkpoint(const std::string& group = layout::kCheckpoint) const;
  /// Attributes of /checkpoint (including spacetime_columns, exits, frames recorded at checkpoint time).
  std::vector<Attribute> read_checkpoint_attributes(const std::string& group = layout::kCheckpoint) const;

  /// /waves (fronts and summary), or nullopt if the file has none. Names are summary.json's: older
  /// files' extras `<name>_<unit>_err` come back as `<name>_err_<unit>`, and their fronts'
  /// end_time_s/end_height_m fill the same fields as death_time_s/death_height_m.
  std::optional<WavesRecord> read_waves(const std::string& group = layout::kWaves) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace silo::store
