// Helpers shared by the sim tests: scenes built particle by particle (through a Checkpoint,
// the engine's plain-data entry point) and a small settled silo.
#pragma once
#include <cmath>
#include <vector>

#include "sim/engine.h"
#include "sim/protocol.h"

namespace silo::sim::testing {

struct Body {
  double x, y, z;
  double vx = 0, vy = 0, vz = 0;
  double wx = 0, wy = 0, wz = 0;
};

// A box with no gravity, well away from everything: 20 x 20 m, depth 1.1 m.
inline SimConfig box_config() {
  SimConfig c;
  c.count = 1;
  c.width_m = 20;
  c.height_m = 20;
  c.depth_m = 1.1;
  c.outlet_width_m = 4;
  c.gravity_g = 0;
  c.threads = 1;
  return c;
}

inline Engine make_engine(SimConfig cfg, const std::vector<Body>& bodies, bool outlet_open = false) {
  cfg.count = static_cast<int>(bodies.size());
  Checkpoint cp;
  cp.outlet_open = outlet_open;
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    const Body& b = bodies[k];
    cp.tag.push_back(static_cast<std::int32_t>(k));
    cp.radius.push_back(cfg.radius_m());
    cp.x.push_back(b.x); cp.y.push_back(b.y); cp.z.push_back(b.z);
    cp.vx.push_back(b.vx); cp.vy.push_back(b.vy); cp.vz.push_back(b.vz);
    cp.wx.push_back(b.wx); cp.wy.push_back(b.wy); cp.wz.push_back(b.wz);
    for (auto* f : {&cp.fx, &cp.fy, &cp.fz, &cp.tx, &cp.ty, &cp.tz}) f->push_back(0.0);
    for (int s = 0; s < kFlatSiloWallSlots * 3; ++s) cp.wall_history.push_back(0.0);
  }
  Engine e(cfg, cp);
  e.refresh_forces();
  return e;
}

// A small silo (lattice start) settled with the plug in, then opened: the base of several tests.
inline SimConfig small_silo_config() {
  SimConfig c;
  c.count = 500;
  c.width_m = 12;
  c.height_m = 80;
  c.outlet_width_m = 4;
  c.settle_max_time_s = 1.5;
  c.settle_ke_per_particle_j = 1e-4;
  c.threads = 1;
  return c;
}

}  // namespace silo::sim::testing
