// A sweep file (silo sweep SWEEP.toml, issue 13): a base scene, fixed overrides, axes of scene keys,
// replicas per point and a drain time; and the grid of points it spans.
//
//   [sweep]
//   name = "quick"
//   scene = "../scenes/default.toml"   # relative to the sweep file; "" or absent = the built-in default
//   replicas = 2                        # runs per point, protocol.seed = seed + k
//   drain_time_s = 3.0
//   set = ["particles.count=600"]       # overrides for every point
//   [[axis]]
//   key = "G"                           # any scene key or alias
//   values = [0.5, 1, 2]                # a list ...
//   [[axis]]
//   key = "E"
//   log_range = [1e4, 1e7, 4]           # ... or `count` values spaced evenly in log (or `range`: evenly)
//
// The points are the Cartesian product of the axes in file order (the last axis varies fastest).
#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace silo::app {

struct SweepAxis {
  std::string key;                   // as written (a scene key or alias)
  std::vector<double> values;
};

struct SweepSpec {
  std::string name = "sweep";
  std::string source;                // the sweep file
  std::string scene;                 // resolved path of the base scene ("" = built-in default)
  std::vector<std::string> sets;     // overrides for every point
  std::vector<SweepAxis> axes;
  int replicas = 1;
  double drain_time_s = 0;           // 0 = the scene's
  bool render = false;               // frames and movie per run (off by default)
};

struct SweepPoint {
  int index = 0;                                     // position in the grid (0-based)
  std::vector<std::pair<std::string, double>> values;  // (axis key, value), in axis order
  std::string label;                                 // e.g. "G=1_E=1e+05": the point's folder name
  std::vector<std::string> sets() const;             // "key=value" for each axis
};

// Reads and checks a sweep file (SceneError-style std::runtime_error naming the file and the entry).
SweepSpec read_sweep(const std::string& path);

// v rounded to 12 significant digits: 1e4 * 1000^(1/3) is 99999.99999999999 in floating point, a scene
// that differs from E = 1e5 in its last bit (its own settled packing, and another realisation of the
// same physics); rounded, it is 1e5, the value a person means. Ranges are rounded so, and the fits and
// figures group points by their rounded scene values (runs made before ranges were rounded join theirs).
double round_to_12_digits(double v);
// Every point of the grid.
std::vector<SweepPoint> sweep_points(const SweepSpec& spec);
// The share of shard i of n (1 ≤ i ≤ n): the points whose position in `points` ≡ i − 1 (mod n).
std::vector<SweepPoint> shard_points(const std::vector<SweepPoint>& points, int i, int n);
// Whether a point lies in the sub-grid of `only` filters ("KEY=V1,V2,...": the point's value on axis
// KEY is one of the V; several filters must all hold). A KEY that is not an axis, or a V that is not
// one of its values (relative tolerance 1e-9), is a std::runtime_error that lists what the grid has.
bool point_selected(const SweepSpec& spec, const SweepPoint& point, const std::vector<std::string>& only);
// The grid in the order shards take it: the points `only` selects first, then the others, each in
// grid order, so that every shard gets its share of what runs now (with no filter: the grid order).
std::vector<SweepPoint> selection_first(const SweepSpec& spec, const std::vector<SweepPoint>& points, const std::vector<std::string>& only);

}  // namespace silo::app
