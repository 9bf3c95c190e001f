#include "sim/init_particles.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace silo::sim {
namespace {

constexpr double kLatticeSpacing = 1.02;   // hexagonal lattice spacing, in diameters
constexpr double kLatticeJitter = 0.01;    // position jitter, in diameters

void set_particle(Particles& p, int k, const SimConfig& cfg, double x, double y, double z) {
  const double R = cfg.radius_m();
  p.tag[k] = k;
  p.x[k] = x;
  p.y[k] = y;
  p.z[k] = z;
  p.radius[k] = R;
  p.mass[k] = cfg.density_kg_per_m3 * 4.0 / 3.0 * M_PI * R * R * R;
}

double mid_plane(const SimConfig& cfg) { return 0.5 * cfg.depth_m; }

void create_lattice(const SimConfig& cfg, const WallList& walls, SplitMix64& rng, Particles& p) {
  const double d = cfg.diameter_m, R = cfg.radius_m();
  const double s = kLatticeSpacing * d, pitch = s * std::sqrt(3.0) / 2.0;
  const double jitter = kLatticeJitter * d;
  const bool planar = cfg.dimension == Dimension::Strict2D;
  int k = 0;
  for (int row = 0; k < cfg.count; ++row) {
    const double y = R + 0.01 * d + row * pitch;
    if (y > cfg.height_m - R) throw std::runtime_error("lattice: only " + std::to_string(k) + " particles fit");
    const double x_start = R + jitter + ((row % 2) ? 0.5 * s : 0.0);
    for (double x = x_start; x <= cfg.width_m - R - jitter && k < cfg.count; x += s) {
      // A site whose jittered sphere could reach a wall of the list is left empty (the hopper's wedge;
      // in the flat silo every site is clear: the rows start R + jitter from the walls).
      if (walls.has_hopper() && walls.within(x, y, R + 2 * jitter, true)) continue;
      const double jx = rng.uniform(-jitter, jitter), jy = rng.uniform(-jitter, jitter);
      const double jz = planar ? 0.0 : rng.uniform(-0.5, 0.5) * std::max(0.0, cfg.depth_m - d);
      set_particle(p, k, cfg, x + jx, y + jy, mid_plane(cfg) + jz);
      ++k;
    }
  }
}

// Random sequential addition: uniform random centres, rejected when they overlap a placed one.
void create_random(const SimConfig& cfg, const WallList& walls, SplitMix64& rng, Particles& p) {
  const double d = cfg.diameter_m, R = cfg.radius_m();
  const bool planar = cfg.dimension == Dimension::Strict2D;
  const double cell = d;
  const int nx = std::max(1, static_cast<int>(cfg.width_m / cell));
  const int ny = std::max(1, static_cast<int>(cfg.height_m / cell));
  const double cx = cfg.width_m / nx, cy = cfg.height_m / ny;
  std::vector<std::vector<int>> cells(static_cast<std::size_t>(nx) * ny);
  const long long max_attempts = 2000LL * cfg.count;
  long long attempts = 0;
  int k = 0;
  while (k < cfg.count) {
    if (++attempts > max_attempts)
      throw std::runtime_error("random init: only " + std::to_string(k) + " of " + std::to_string(cfg.count) +
                               " particles could be placed without overlap; use protocol.init = \"lattice\"");
    const double x = rng.uniform(R, cfg.width_m - R);
    const double y = rng.uniform(R, cfg.height_m - R);
    const double z = planar ? mid_plane(cfg) : rng.uniform(R, std::max(R, cfg.depth_m - R));
    const int ix = std::min(nx - 1, static_cast<int>(x / cx)), iy = std::min(ny - 1, static_cast<int>(y / cy));
    bool free = !walls.has_hopper() || !walls.within(x, y, R, true);
    for (int oy = std::max(0, iy - 1); oy <= std::min(ny - 1, iy + 1) && free; ++oy)
      for (int ox = std::max(0, ix - 1); ox <= std::min(nx - 1, ix + 1) && free; ++ox)
        for (int j : cells[static_cast<std::size_t>(oy) * nx + ox]) {
          const double dx = x - p.x[j], dy = y - p.y[j], dz = z - p.z[j];
          if (dx * dx + dy * dy + dz * dz < d * d) { free = false; break; }
        }
    if (!free) continue;
    set_particle(p, k, cfg, x, y, z);
    const double v = cfg.init_speed_m_per_s;
    p.vx[k] = rng.uniform(-v, v);
    p.vy[k] = rng.uniform(-v, v);
    p.vz[k] = planar ? 0.0 : rng.uniform(-v, v) * 0.1;
    cells[static_cast<std::size_t>(iy) * nx + ix].push_back(k);
    ++k;
  }
}

}  // namespace

int lattice_capacity(const SimConfig& cfg, double spacing, double height) {
  // Counted in doubles and capped at INT_MAX: a wide, tall silo (W = 1e6 m, H = 1e4 m) holds more sites
  // than an int (it overflowed to "at most -1786870108 fit").
  const double R = cfg.radius_m(), pitch = spacing * std::sqrt(3.0) / 2.0;
  const double rows = std::max(0.0, std::floor((height - 2 * R - 0.01 * cfg.diameter_m) / pitch) + 1);
  const double even = std::max(0.0, std::floor((cfg.width_m - cfg.diameter_m - 2 * kLatticeJitter * cfg.diameter_m) / spacing) + 1);
  const double odd = std::max(0.0, std::floor((cfg.width_m - cfg.diameter_m - 2 * kLatticeJitter * cfg.diameter_m - 0.5 * spacing) / spacing) + 1);
  const double sites = std::ceil(rows / 2) * even + std::floor(rows / 2) * odd;
  return sites >= static_cast<double>(std::numeric_limits<int>::max()) ? std::numeric_limits<int>::max() : static_cast<int>(sites);
}

void create_particles(const SimConfig& cfg, const WallList& walls, SplitMix64& rng, Particles& p) {
  p.resize(cfg.count);
  if (cfg.init == InitMethod::Lattice)
    create_lattice(cfg, walls, rng, p);
  else
    create_random(cfg, walls, rng, p);
}

}  // namespace silo::sim
