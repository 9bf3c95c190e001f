// The settled-packing cache. Settling is the slow part of a run (30,000 spheres take ~10 s of
// simulated time); every run that shares the parameters that settling depends on (particles,
// material, silo width, height and depth, gravity, time step, protocol and seed, model) reuses
// the packing. The outlet width is not among them: the plug makes the bottom flat.
// Files: $SILO_CACHE_DIR, else $XDG_CACHE_HOME/silo, else ~/.cache/silo; settled-<key>.bin, and
// beside it settled-<key>.settle.json, the settle's own record (converged or not, final KE per
// particle, simulated time, steps). A packing is read back with that record; a .bin without one
// (an older silo's) is not trusted: the scene is settled afresh and both files are rewritten.
#pragma once
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/progress.h"
#include "app/scene.h"
#include "sim/engine.h"
#include "sim/protocol.h"

namespace silo::app {

std::string cache_directory();
std::string settle_key(const sim::SimConfig& cfg);     // hex digest of what settling depends on

// Thrown by prepare_settled when a stop was requested (SIGINT/SIGTERM, app/pipeline/signals.h) while it
// settled: nothing is cached, and the caller reports the interrupted run.
struct SettleInterrupted : std::runtime_error {
  SettleInterrupted(double t_s, std::int64_t steps)
      : std::runtime_error("interrupted while settling"), settle_time_s(t_s), settle_steps(steps) {}
  double settle_time_s;
  std::int64_t settle_steps;
};

struct Prepared {
  std::unique_ptr<sim::Engine> engine;    // settled, outlet open, clock at zero
  sim::SettleResult settle;               // fresh, or the cached packing's own record
  bool from_cache = false;
  std::string cache_file;
  double settle_wall_s = 0;
  std::vector<std::string> warnings;      // settle_warning() when the settle did not converge; a settle carried by more drag
  double settle_damping_per_s = 0;        // the drag that carried a settle retried with more (0: the scene's own)
};

// The drag a settle is tried again with when the scene's own let its collapse press grains beyond the
// contact model's range: max(5 c, 2.2 sqrt(g G / d)) (docs/sweep.md, "The high-G, low-E corners").
double settle_retry_damping_per_s(const sim::SimConfig& cfg);
// Whether a SimError's message says the settle's collapse pressed grains beyond the contact model's
// range or through a wall (what more drag carries; prepare_settled retries it, silo run's message says so).
bool collapse_failure(const std::string& what);

// The warning for a settle that stopped at its cap above its KE target; "" when it converged.
// prepare_settled prints it (Progress::message); write_summary lists it in summary.json "warnings".
std::string settle_warning(const sim::SettleResult& r, const sim::SimConfig& cfg);

// The settle record next to a cached packing: <cache_file without .bin>.settle.json.
std::string settle_record_path(const std::string& cache_file);
void write_settle_record(const std::string& path, const sim::SettleResult& r);   // atomic; throws on failure
// Removes DIR's NAME.tmpPID files whose process has gone (a killed settle's half-written cache entry);
// returns how many.
int remove_orphaned_temporaries(const std::string& dir);
bool read_settle_record(const std::string& path, sim::SettleResult& r);          // false if absent or invalid

// The settled engine for a scene, from the cache or by settling (and then caching) it; a settle whose
// collapse presses grains beyond the model's range is tried again with more drag (up to twice).
// open = false leaves the plug in (the GUI opens it when the user asks).
Prepared prepare_settled(const sim::SimConfig& cfg, Progress& progress, bool use_cache = true, bool open = true);

}  // namespace silo::app
