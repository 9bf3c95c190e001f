// The fidelity ladder of `silo accuracy`: the reference and the rungs measured against it.
// Each rung is the scene loaded with the reference's overrides and then its own scene-key
// switches (model.dimension, model.precision, time.dt_rule), so a rung differs from the
// reference only in the switches it names. The replica is the reference again from a start with
// one particle moved by kReplicaShift_m: its errors are the chaos floor, what any perturbation of
// a chaotic flow gives, and every rung's errors are read next to it (docs/accuracy.md).
#pragma once
#include <string>
#include <vector>

namespace silo::app {

inline constexpr double kReplicaShift_m = 1e-9;  // the replica's displacement of one particle along x

struct Rung {
  std::string name;                  // e.g. "contact_dt"
  std::vector<std::string> sets;     // its own overrides, key=value, applied after the reference's
  bool perturbed_start = false;      // start from the reference's checkpoint with one x moved by kReplicaShift_m
  std::string description;           // one line for the docs and --help
};

// The reference's overrides: quasi-2D, double precision, the scene file's fixed time.dt_s.
const std::vector<std::string>& reference_sets();
// Every rung, reference first.
const std::vector<Rung>& rung_table();
// The rungs named in a comma-separated list ("" = all), in table order, reference always first.
// Throws std::invalid_argument naming an unknown rung and listing the known ones.
std::vector<Rung> select_rungs(const std::string& names_csv);
// The overrides that select a rung from any scene: the reference's, then the rung's (a rung's key wins).
std::vector<std::string> full_overrides(const Rung& rung);
// The same overrides as TOML lines ("[model]\ndimension = \"2d\"\n..."), for a scene file.
std::string overrides_as_toml(const std::vector<std::string>& sets);

}  // namespace silo::app
