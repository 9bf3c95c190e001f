#include "app/memory_budget.h"

#include <malloc.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "analysis/wave_beam.h"
#include "analysis/wave_tracker.h"
#include "app/sampling.h"
#include "app/thinned_record.h"
#include "app/scene_file.h"

namespace silo::app {
namespace {

std::string mb(double bytes) {
  std::ostringstream s;
  s.precision(bytes >= 1e10 ? 0 : 1);
  if (bytes >= 1e9)
    s << std::fixed << bytes / 1e9 << " GB";
  else
    s << std::fixed << bytes / 1e6 << " MB";
  return s.str();
}

double heap_in_use_bytes() {
  const struct mallinfo2 m = mallinfo2();
  return static_cast<double>(m.uordblks) + static_cast<double>(m.hblkhd);
}

// The heap the run's two trackers take at n bins, by building them.
double tracker_bytes_at(const Scene& s, std::size_t n_bins) {
  std::vector<double> heights(n_bins);
  for (std::size_t j = 0; j < n_bins; ++j) heights[j] = (static_cast<double>(j) + 0.5) * s.output.bin_height_m;
  const double before = heap_in_use_bytes();
  const analysis::WaveTracker flow(heights, flow_wave_config(s));
  const analysis::WaveTracker still(heights, static_front_config(s));
  return heap_in_use_bytes() - before;
}

// Bytes of a cgroup v2 limit (memory.max), or infinity.
double cgroup_limit_bytes() {
  std::ifstream f("/sys/fs/cgroup/memory.max");
  std::string v;
  if (!(f >> v) || v == "max") return INFINITY;
  char* end = nullptr;
  const double b = std::strtod(v.c_str(), &end);
  return end && *end == '\0' && b > 0 ? b : INFINITY;
}

double meminfo_available_bytes() {
  std::ifstream f("/proc/meminfo");
  std::string key, unit;
  double kb = 0;
  while (f >> key >> kb) {
    std::getline(f, unit);
    if (key == "MemAvailable:") return kb * 1024.0;
  }
  return INFINITY;
}

}  // namespace

double MemoryEstimate::total_bytes() const {
  double t = 0;
  for (const auto& i : items) t += i.bytes;
  return t;
}

const MemoryItem& MemoryEstimate::largest() const {
  return *std::max_element(items.begin(), items.end(),
                           [](const MemoryItem& a, const MemoryItem& b) { return a.bytes < b.bytes; });
}

MemoryEstimate estimate_run_memory(const Scene& s, bool draws_frames) {
  MemoryEstimate e;
  e.items.push_back({"the program and its libraries", kProgramBytes});
  const double n_bins = std::max(8.0, std::ceil(s.sim.height_m / s.output.bin_height_m));
  // Trackers: linear in the bins (a + b·n), from two sizes built here.
  const double t256 = tracker_bytes_at(s, 256), t512 = tracker_bytes_at(s, 512);
  // Under AddressSanitizer (make test-asan) glibc's mallinfo2 sees none of the heap: the value measured
  // on this build's Release binary stands in (docs/bench.md, "Memory a run needs").
  const double per_bin = t512 > t256 ? (t512 - t256) / 256.0 : kTrackerBytesPerBinMeasured;
  const double fixed = std::max(0.0, t256 - 256.0 * per_bin);
  std::ostringstream what;
  what.precision(3);
  what << "the wave trackers (" << static_cast<long long>(n_bins) << " height bins of " << s.output.bin_height_m
       << " m, " << per_bin / 1e3 << " kB each)";
  e.items.push_back({what.str(), fixed + per_bin * n_bins});
  // The beam history keeps every column of the drain (a float and a mask byte per bin), thinned past
  // its cap.
  const analysis::BeamParams beam;
  const double columns = s.sim.drain_time_s / (sample_every_steps(s) * s.sim.dt_s) + 1;
  e.items.push_back({"the flow-wave beam history",
                     std::min(n_bins * columns, static_cast<double>(beam.max_values)) * (sizeof(float) + 1)});
  if (s.output.vtk) {
    // spacetime.vti is written at the end from a record of vy, φ and the anomaly kept in memory
    // (app/vtk_output.h), thinned to at most 4096 columns (app/thinned_record.h), in vectors that grow
    // by doubling (up to 2×). Before the thinning it grew with the drain's length (bench/soak.sh: 419 s
    // of drain of the default scene took RSS from 227 to 408 MB).
    const double kept = std::min(columns, 4096.0);
    e.items.push_back({"the spacetime.vti record (output.vtk; " + std::to_string(static_cast<long long>(kept)) +
                           " columns × " + std::to_string(static_cast<long long>(n_bins)) + " bins × vy, phi, anomaly)",
                       2.0 * kept * ThinnedRecord::bytes_per_column(static_cast<std::size_t>(n_bins), 3)});
  }
  if (draws_frames) {
    // Raw vy and its anomaly (app/render_output.h), 4096 columns each (SpacetimeHistory, a ThinnedRecord),
    // and the means drawn from them each frame.
    e.items.push_back({"the live spacetime panel (2 × 4096 columns × " + std::to_string(static_cast<long long>(n_bins)) +
                           " bins)",
                       2 * 4096.0 * (ThinnedRecord::bytes_per_column(static_cast<std::size_t>(n_bins), 1) +
                                     n_bins * sizeof(double))});
    const double px = static_cast<double>(s.output.frame_width_px) * s.output.frame_height_px;
    // RGBA render target, RGB readback, PNG and movie copies; the frame queue (4 frames) holds
    // x, y, z, vx, vy, vz, radius per particle.
    e.items.push_back({"the frame images (" + std::to_string(s.output.frame_width_px) + " × " +
                           std::to_string(s.output.frame_height_px) + " px)",
                       px * 16.0 + 4.0 * s.sim.count * 7 * sizeof(double)});
  }
  e.items.push_back({"the particles (" + std::to_string(s.sim.count) + " spheres)", kPerParticleBytes * s.sim.count});
  const double cell = s.sim.diameter_m + s.sim.skin_m;
  const double cells = std::ceil(s.sim.width_m / cell) * std::ceil(s.sim.height_m / cell);
  std::ostringstream grid;
  grid.precision(3);
  grid << "the neighbour grid (" << cells / 1e6 << " million cells)";
  e.items.push_back({grid.str(), 8.0 * cells});
  return e;
}

double available_memory_bytes() {
  if (const char* v = std::getenv("SILO_MEMORY_LIMIT_BYTES")) {
    char* end = nullptr;
    const double b = std::strtod(v, &end);
    if (end != v && b > 0) return b;
  }
  return std::min(meminfo_available_bytes(), cgroup_limit_bytes());
}

std::optional<std::string> memory_refusal(const MemoryEstimate& e, double available) {
  const double need = e.total_bytes();
  if (!(need > available)) return std::nullopt;
  const MemoryItem& big = e.largest();
  return "this run needs about " + mb(need) + " of memory and " + mb(available) +
         " is available; the largest part is " + big.what + ", " + mb(big.bytes) +
         " (a shorter silo, coarser output.bin_height_m, fewer spheres or smaller frames need less)";
}

void check_run_memory(const Scene& s, bool draws_frames) {
  if (auto m = memory_refusal(estimate_run_memory(s, draws_frames), available_memory_bytes()))
    throw SceneError(s.source + ": " + *m);
}

}  // namespace silo::app
