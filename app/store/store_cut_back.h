// Cutting a killed run file back to its checkpoint, for `silo run --resume` (issue 15).
//
// A kill can land inside StoreWriter::flush(). HDF5 1.10 (no SWMR) writes the metadata of a flush in no
// order of ours, so the file can then hold a half-written frame group after the checkpoint, a chunk whose
// rewrite was torn (its Fletcher32 checksum fails), or a half-replaced checkpoint. Editing such a file in
// place (truncating datasets, deleting frame groups) fails on exactly those objects. So a resume does not
// edit: it writes a new file holding what the newest whole checkpoint counts, from the parts of the old
// one that a flush had completed, and renames it over the old one. The old file is untouched until that
// rename, so a resume that fails leaves the run as it was.
//
// What makes the counted parts readable (StoreWriter): every checkpoint is flushed after the appends it
// counts (two H5Fflush calls); the previous checkpoint is kept until the next one is whole; and the
// spacetime and discharge datasets are unfiltered apart from their checksum, so the rewrite of their last
// chunk writes the same bytes for the rows before it. A torn last chunk is therefore read once more
// without its checksum, for the counted rows only, and the report says so.
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace silo::store {

struct CutBackReport {
  std::string checkpoint;            ///< the checkpoint group used (layout::kCheckpoint unless it was not whole)
  std::int64_t spacetime_columns = 0, exits = 0, frames = 0;  ///< what the new file holds
  std::vector<std::string> notes;    ///< what was repaired or dropped, one sentence each
};

/// Replace `path` by a file that holds exactly the state of its newest whole checkpoint (see above).
/// Throws StoreError, with `path` unchanged, if no checkpoint is whole or the rows it counts cannot be read.
CutBackReport cut_back_to_checkpoint(const std::filesystem::path& path);

}  // namespace silo::store
