// StoreWriter: writes run.h5 while the run goes on (layout in docs/store.md, names in layout.h).
//
// Crash safety: "a killed run leaves a readable file that holds everything up to the last flush()".
// HDF5 1.10 without SWMR gives no ordering guarantee for writes between flushes: metadata may be
// evicted half-updated, and a compressed chunk that is rewritten (the growing tail chunk of an
// extendible dataset) is freed and reallocated, possibly over the bytes that the on-disk B-tree of the
// last flush still points to. So this writer STAGES everything in memory and touches the file only
// inside flush(): it writes the staged data, then H5Fflush()es. Between flushes the file on disk is
// exactly the state of the last flush, whatever happens to the process. A kill inside flush() itself
// (a few ms) can leave the chunk being rewritten failing its checksum, objects after the checkpoint
// half-written, or the datasets extended to different lengths: so the extendible datasets are
// uncompressed (a chunk keeps its place, and its rewrite writes the same bytes for its old rows), each
// checkpoint is flushed after what it counts, the previous checkpoint is kept until the next is whole,
// and a resume rewrites the file from what its checkpoint counts (store_cut_back.h). StoreReader
// returns the rows before a damaged chunk with a warning (docs/store.md has the measured rates).
// SWMR was rejected: it forbids creating groups/datasets after the switch (we add a group per frame),
// and a crashed SWMR file needs h5clear before ordinary tools can open it.
//
// Memory: staged data is held until flush(); call flush() every few seconds. As a backstop the writer
// flushes by itself once StoreOptions::auto_flush_bytes (64 MiB) are staged, so memory stays bounded
// even if the app forgets. staged_bytes() tells how much is waiting.
// Not thread-safe: use one StoreWriter from one thread (the store consumer thread).
#pragma once
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "app/store/attribute.h"
#include "app/store/layout.h"
#include "app/store/records.h"
#include "sim/checkpoint.h"
#include "sim/snapshot.h"

namespace silo::store {

/// How the writer lays data out on disk.
struct StoreOptions {
  bool spacetime_float32 = false;      ///< store /spacetime/vy and phi as float32 (half the size; not bitwise)
  bool frames_float32 = false;         ///< store frame positions/velocities/radii as float32
  int deflate_level = 0;               ///< /spacetime/vy and phi compression (0 = none, 1..9); 1D datasets are raw
  int frame_deflate_level = 1;         ///< frames (doubles compress little; level 1 is cheap)
  int checkpoint_deflate_level = 1;    ///< checkpoint (mostly for the zero wall histories)
  std::size_t spacetime_chunk_bytes = 1 << 16;  ///< target size of one [rows x height] chunk
  bool overwrite = true;               ///< replace an existing file; false: StoreError if it exists
  std::string writer = {};             ///< root attribute silo_version (e.g. "silo 0.1.0 (commit …)"); "" = none
  std::size_t auto_flush_bytes = std::size_t{64} << 20;  ///< flush by itself once this much is staged (0 = never)
};

/// Creates an HDF5 run file and appends to it; see the file comment for the flush contract.
class StoreWriter {
 public:
  /// Create `path` (truncating it unless options.overwrite is false), write the /scene attributes and
  /// flush, so even a run killed at once leaves a valid file with its scene. Throws StoreError.
  StoreWriter(const std::filesystem::path& path, const std::vector<Attribute>& scene, StoreOptions options = {});
  /// Continue a run file from its checkpoint (`silo run --resume`): cut_back_to_checkpoint(path)
  /// (store_cut_back.h: the file is rewritten to hold exactly what its newest whole checkpoint counts,
  /// whatever a kill inside a flush left), then reopen(). Throws StoreError, leaving the file as it was,
  /// if it is missing, not HDF5, has no whole checkpoint, or holds less than its checkpoint counts.
  static StoreWriter resume(const std::filesystem::path& path, StoreOptions options = {});
  /// Reopen a file that cut_back_to_checkpoint() wrote (or any whole one) to append after its
  /// checkpoint: every appended dataset is cut back to what /checkpoint counts (its attributes
  /// spacetime_columns, exits, frames) and frames after it are deleted. /scene, /waves and /checkpoint
  /// are kept until replaced. Editing in place, it fails on a file a kill left half-written: use resume().
  static StoreWriter reopen(const std::filesystem::path& path, StoreOptions options = {});
  /// Calls close(); errors are swallowed (call close() yourself to see them).
  ~StoreWriter();
  StoreWriter(StoreWriter&&) noexcept;
  StoreWriter& operator=(StoreWriter&&) noexcept;
  StoreWriter(const StoreWriter&) = delete;
  StoreWriter& operator=(const StoreWriter&) = delete;

  /// Stage n = time_s.size() spacetime columns (rows of the [time x height] datasets).
  /// height_m: the bin centres; required (non-empty) on the first call, afterwards empty or identical.
  /// vy_m_per_s: n x H values, row-major [column][height]. phi: n x H values, or empty on every call
  /// (the presence of phi is fixed by the first call that passes heights). Throws StoreError on a size mismatch.
  void append_spacetime_columns(std::span<const double> time_s, std::span<const double> height_m,
                                std::span<const double> vy_m_per_s, std::span<const double> phi = {});

  /// Stage exits: particle tags and their exit times (same length). /discharge/count gets the running total.
  void append_exits(std::span<const std::int32_t> tag, std::span<const double> time_s);

  /// Stage a frame (copied); it becomes /frames/<index> with index 0, 1, 2, ... Returns the index.
  /// live_fronts: the fronts the trackers follow at this frame (stored as the frame's live_fronts table).
  std::int64_t write_frame(const sim::Snapshot& snapshot, std::span<const WaveFrontRecord> live_fronts = {});

  /// Stage a checkpoint (copied); at flush it replaces /checkpoint. It records how many spacetime
  /// columns, exits and frames had been appended when this was called (for a consistent resume).
  void write_checkpoint(const sim::Checkpoint& checkpoint);

  /// Stage the wave results; at flush they replace `group` (/waves: the flow waves; /waves_static: the
  /// opening front and the static-packing traces) with its fronts and summary attributes.
  void write_waves(std::span<const WaveFrontRecord> fronts, const WaveSummaryRecord& summary,
                   const std::string& group = layout::kWaves);

  /// Write everything staged, then H5Fflush: after it returns, a killed process leaves all of it readable.
  void flush();

  /// flush() and close the file. Idempotent; the writer is unusable afterwards.
  void close();

  /// False after close().
  bool is_open() const;
  /// The file being written.
  const std::filesystem::path& path() const;
  /// Spacetime columns appended so far (flushed or staged).
  std::int64_t spacetime_columns() const;
  /// Spacetime columns already on disk (as of the last flush).
  std::int64_t flushed_spacetime_columns() const;
  /// Exits appended so far.
  std::int64_t exits() const;
  /// Frames appended so far.
  std::int64_t frames() const;
  /// Bytes of data staged in memory, waiting for the next flush.
  std::size_t staged_bytes() const;

 private:
  struct Impl;
  explicit StoreWriter(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace silo::store
