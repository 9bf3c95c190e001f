// Particles: the engine's structure-of-arrays state. A particle's identity is its `tag`,
// kept apart from its index (memory order), which changes when particles are re-sorted for
// locality or removed at the outlet. Nothing observable may depend on the index.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace silo::sim {

// Wall contact history slots per particle: each wall (or the bottom with its outlet corners) keeps its own.
enum WallSlot : int { kWallXLo = 0, kWallXHi, kWallZLo, kWallZHi, kWallBottom, kWallSlots };

struct Particles {
  std::vector<std::int32_t> tag;
  std::vector<double> x, y, z;           // position, m
  std::vector<double> vx, vy, vz;        // velocity, m/s
  std::vector<double> wx, wy, wz;        // angular velocity, rad/s
  std::vector<double> fx, fy, fz;        // force of the last evaluation, N
  std::vector<double> tx, ty, tz;        // torque of the last evaluation, N m
  std::vector<double> radius;            // m
  std::vector<double> mass;              // kg
  // Tangential displacement per wall, m: wall_h[slot * 3 + xyz][i] (one array per slot and
  // component, so the wall kernel reads them contiguously; checkpoints hold them as [i][slot][xyz]).
  std::vector<double> wall_h[kWallSlots * 3];
  std::vector<std::uint8_t> wall_touch;  // bit per wall slot: that slot holds a history (is touching)

  std::size_t size() const { return tag.size(); }

  // Every per-particle array with one value per particle, for resize/permute/erase in one place.
  template <class F>
  void for_each_scalar_array(F&& f) {
    f(x); f(y); f(z); f(vx); f(vy); f(vz); f(wx); f(wy); f(wz);
    f(fx); f(fy); f(fz); f(tx); f(ty); f(tz); f(radius); f(mass);
    for (auto& h : wall_h) f(h);
  }

  void resize(std::size_t n) {
    tag.resize(n);
    for_each_scalar_array([n](std::vector<double>& a) { a.resize(n, 0.0); });
    wall_touch.resize(n, 0);
  }

  // Reorder so that new index k holds old index order[k]. order may be shorter than size()
  // (the particles it leaves out are dropped).
  void gather(const std::vector<std::int32_t>& order);

  // Wall histories of particle i as [slot][xyz] (the checkpoint layout), and back.
  void wall_history_of(std::size_t i, double out[kWallSlots * 3]) const {
    for (int s = 0; s < kWallSlots * 3; ++s) out[s] = wall_h[s][i];
  }
  void set_wall_history(std::size_t i, const double in[kWallSlots * 3]) {
    for (int s = 0; s < kWallSlots * 3; ++s) wall_h[s][i] = in[s];
  }
};

}  // namespace silo::sim
