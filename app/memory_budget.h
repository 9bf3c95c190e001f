// The memory a run will need, estimated before anything large is allocated, and the refusal when the
// machine cannot hold it (issue 15: `--set H=1e7 --set N=100` allocated 5.7 GB of wave-tracker rings
// and died of bad_alloc after 149 s; H = 1e5 m took 4.8 GB for 100 spheres).
//
// What grows with the scene, per item (measured on this build, docs/bench.md "Memory a run needs"):
//   - the two wave trackers (flow waves, static front): rings, slant stacks, lag tables and spectra,
//     all sized by the number of height bins n = H / output.bin_height_m, linear in n. They are
//     measured, not modelled: two small trackers (256 and 512 bins) with the scene's own settings are
//     built and the heap they take is read (glibc mallinfo2), which gives the line a + b·n;
//   - the beam history of the flow-wave frequency (capped by BeamParams::max_values);
//   - the live spacetime panel's history when frames are drawn (SpacetimeHistory, 4096 columns × n);
//   - the particles: kPerParticleBytes each (arrays, neighbour list, contact histories);
//   - the neighbour list's 2D cell grid: (W / cell) × (H / cell) cells of 8 bytes (cell = d + skin);
//   - the frames: the image buffers (width × height px) and the frame queue's snapshots;
//   - with output.vtk, the spacetime record that spacetime.vti is written from at the end (at most 4096
//     columns, thinned past that).
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "app/scene.h"

namespace silo::app {

struct MemoryItem {
  std::string what;   // e.g. "the wave trackers (100000 height bins × 47.2 kB)"
  double bytes = 0;
};

struct MemoryEstimate {
  std::vector<MemoryItem> items;
  double total_bytes() const;
  const MemoryItem& largest() const;
};

// Bytes per particle outside the cell grid: position, velocity, spin, force and torque arrays, the
// neighbour list and its contact histories (bench/size_scaling.sh: 517 MB at 300,000 spheres against
// 126 MB at 30,000, i.e. 1.45 kB per sphere; 2 kB leaves room for denser contacts).
inline constexpr double kPerParticleBytes = 2048;

// silo's code, VTK, OSMesa and HDF5 mapped in, before any scene: 108 MB RSS on the 300-sphere tiny scene.
inline constexpr double kProgramBytes = 100e6;

// The two trackers' bytes per height bin, as measured on the Release build (47.7 kB, 18 Dec 2026):
// used where the heap cannot be read (sanitizer builds).
inline constexpr double kTrackerBytesPerBinMeasured = 47.7e3;

// draws_frames: the run renders frames (PNG, movie or the GUI) and keeps the live spacetime panel.
MemoryEstimate estimate_run_memory(const Scene& scene, bool draws_frames);

// The memory this process may use: MemAvailable from /proc/meminfo, the cgroup's memory.max if lower,
// or SILO_MEMORY_LIMIT_BYTES when set (tests, and users who want a tighter bound).
double available_memory_bytes();

// A message naming the estimate, its largest item and the limit if the run does not fit; nothing if it
// does. (Pure: the limit is passed in.)
std::optional<std::string> memory_refusal(const MemoryEstimate& estimate, double available_bytes);

// estimate_run_memory + available_memory_bytes + memory_refusal; throws SceneError (exit 2) naming the
// scene's source when the run does not fit.
void check_run_memory(const Scene& scene, bool draws_frames);

}  // namespace silo::app
