// Helpers shared by the store tests: a scratch directory per test, deterministic awkward data,
// bitwise comparison of doubles.
#pragma once
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/checkpoint.h"
#include "sim/snapshot.h"

namespace silo::store::test {

/// A fresh directory under the system temp dir, removed with its contents on destruction.
class ScratchDir {
 public:
  /// Named after the running test, plus the process id.
  ScratchDir();
  ~ScratchDir();
  /// A path inside the directory.
  std::filesystem::path file(const std::string& name) const { return dir_ / name; }

 private:
  std::filesystem::path dir_;
};

/// n doubles from a fixed-seed generator, salted with awkward values (NaN, -0, denormal, +-huge, inf).
std::vector<double> awkward_doubles(std::size_t n, std::uint64_t seed);
/// n int32 from a fixed-seed generator (including INT32_MIN/MAX).
std::vector<std::int32_t> awkward_ints(std::size_t n, std::uint64_t seed);

/// True if both vectors have the same length and identical bit patterns (NaN == NaN, -0 != +0).
bool bitwise_equal(const std::vector<double>& a, const std::vector<double>& b);

/// A snapshot of n particles with awkward values.
sim::Snapshot make_snapshot(std::size_t n, std::uint64_t seed);
/// A checkpoint of n particles, `pairs` contact pairs and `exits` exits, with awkward values.
sim::Checkpoint make_checkpoint(std::size_t n, std::size_t pairs, std::size_t exits, std::uint64_t seed);
/// Field-by-field bitwise comparison; returns "" if equal, else the name of the first differing field.
std::string checkpoint_difference(const sim::Checkpoint& a, const sim::Checkpoint& b);
/// Same for snapshots.
std::string snapshot_difference(const sim::Snapshot& a, const sim::Snapshot& b);

}  // namespace silo::store::test
