// Reading a file that may crash HDF5, in a child process first. Debian's HDF5 1.10.8 is not robust to
// damaged metadata: fuzz/fuzz_store.cpp found a SEGV in H5A__close, a bad free and an overlapping
// memcpy in H5HG_read within a thousand mutations of a real run.h5, none of them in silo's code. So
// `silo analyze`, `silo render` and `--resume` first read the whole file (every read they make) in a
// forked child; if HDF5 kills it, the file is refused with a clear message instead of silo crashing.
// The same fuzzer found a damaged global heap on which HDF5 reads for ever (H5HG_read inside H5Aread), so
// the child also has a time limit, far above what a sound file needs; past it, the file is refused too.
// (The data is read twice: tens of ms for a default-scene run.h5.)
#pragma once
#include <filesystem>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

namespace silo::store {

class StoreReader;

// What a command reads of a file, given the open reader. Throws StoreError.
using StoreReads = std::function<void(const StoreReader&)>;

// Every read StoreReader offers: render's and the checkpoint (--resume; the fuzz target,
// fuzz/fuzz_store.cpp).
void read_everything(const StoreReader& reader);
// What `silo analyze` reads: the scene, the spacetime field, the exits.
void read_for_analysis(const StoreReader& reader);
// What `silo render` reads: the analysis's, every frame with its live fronts, both wave groups.
void read_for_render(const StoreReader& reader);

// The child's time limit for a file of `bytes`: 30 s plus 1 s per 10 MB (reading a sound 30,000-sphere
// run.h5 of 100 frames, 240 MB, takes about 2 s). SILO_READ_TIME_LIMIT_S, if set, replaces it.
double read_time_limit_s(std::uintmax_t bytes);

// Opens path and does `reads` in a child process: nothing if the child finished (the reads done, or a
// StoreError, which the caller will meet itself), else a message naming the file and how HDF5 died or
// that it did not finish within `time_limit_s` (default: read_time_limit_s of the file's size; the child
// is then killed).
std::optional<std::string> crash_reading(const std::filesystem::path& path, const StoreReads& reads = read_everything,
                                         std::optional<double> time_limit_s = std::nullopt);

// Throws StoreError with crash_reading's message, if any.
void refuse_if_reading_crashes(const std::filesystem::path& path, const StoreReads& reads = read_everything);

}  // namespace silo::store
