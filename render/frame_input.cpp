#include "render/frame_input.h"

#include <algorithm>
#include <cmath>

#include "sim/config.h"
#include "sim/snapshot.h"
#include "sim/walls/wall_list.h"

namespace silo::render {

void FrameInput::set_particles(const sim::Snapshot& snap) {
  time_s = snap.time_s;
  x_m = snap.x;
  y_m = snap.y;
  vy_m_per_s = snap.vy;
  radius_m = snap.radius;
}

void FrameInput::set_scene(const sim::SimConfig& cfg) {
  width_m = cfg.width_m;
  height_m = cfg.height_m;
  outlet_width_m = cfg.outlet_width_m;
  wall_segments_m.clear();
  for (const sim::Polyline& line : sim::WallList(cfg).outline(false))
    for (std::size_t k = 1; k < line.size(); ++k)
      wall_segments_m.push_back({line[k - 1].first, line[k - 1].second, line[k].first, line[k].second});
  labels.gravity_g = cfg.gravity_g;
  labels.youngs_modulus_pa = cfg.youngs_modulus_pa;
  labels.outlet_width_m = cfg.outlet_width_m;
  const double v = default_vy_range_m_per_s(cfg);
  vy_min_m_per_s = -v;
  vy_max_m_per_s = v;
  if (radius_m.size() != x_m.size()) radius_m.assign(x_m.size(), cfg.radius_m());
}

double default_vy_range_m_per_s(const sim::SimConfig& cfg) {
  //   v = 2 m/s × sqrt(G / 1) × (D / 15 m)^1.5 × (63.1 m / W)
  const double raw = 2.0 * std::sqrt(std::max(cfg.gravity_g, 1e-9)) * std::pow(cfg.outlet_width_m / 15.0, 1.5) *
                     (63.1 / std::max(cfg.width_m, 1e-9));
  const double mag = std::pow(10.0, std::floor(std::log10(raw) + 1e-12));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (raw <= m * mag * (1 + 1e-9)) return m * mag;
  return 10.0 * mag;
}

FrameInput make_frame_input(const sim::Snapshot& snap, const sim::SimConfig& cfg) {
  FrameInput in;
  in.set_particles(snap);
  in.set_scene(cfg);
  return in;
}

}  // namespace silo::render
