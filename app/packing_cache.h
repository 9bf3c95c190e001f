// The settled-packing cache. Settling is the slow part of a run (30,000 spheres take ~10 s of
// simulated time); every run that shares the parameters that settling depends on (particles,
// material, silo width, height and depth, gravity, time step, protocol and seed, model) reuses
// the packing. The outlet width is not among them: the plug makes the bottom flat.
// Files: $SILO_CACHE_DIR, else $XDG_CACHE_HOME/silo, else ~/.cache/silo; settled-<key>.bin.
#pragma once
#include <functional>
#include <memory>
#include <string>

#include "app/progress.h"
#include "app/scene.h"
#include "sim/engine.h"
#include "sim/protocol.h"

namespace silo::app {

std::string cache_directory();
std::string settle_key(const sim::SimConfig& cfg);     // hex digest of what settling depends on

struct Prepared {
  std::unique_ptr<sim::Engine> engine;    // settled, outlet open, clock at zero
  sim::SettleResult settle;
  bool from_cache = false;
  std::string cache_file;
  double settle_wall_s = 0;
};

// The settled engine for a scene, from the cache or by settling (and then caching) it.
// open = false leaves the plug in (the GUI opens it when the user asks).
Prepared prepare_settled(const sim::SimConfig& cfg, Progress& progress, bool use_cache = true, bool open = true);

}  // namespace silo::app
