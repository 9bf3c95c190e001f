// Particles: the engine's structure-of-arrays state. A particle's identity is its `tag`,
// kept apart from its index (memory order), which changes when particles are re-sorted for
// locality or removed at the outlet. Nothing observable may depend on the index.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace silo::sim {

// The wall contact history slots a particle holds by default: the flat silo's five (sim/walls/wall_list.h
// names them; a hopper has more, set with set_wall_slots).
inline constexpr int kFlatSiloWallSlots = 5;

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
  std::vector<std::vector<double>> wall_h = std::vector<std::vector<double>>(kFlatSiloWallSlots * 3);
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

  int wall_slots() const { return static_cast<int>(wall_h.size() / 3); }
  // Sets the number of wall history slots (before any particle is created).
  void set_wall_slots(int slots) { wall_h.assign(static_cast<std::size_t>(slots) * 3, std::vector<double>(size(), 0.0)); }

  // Wall histories of particle i as [slot][xyz] (the checkpoint layout; wall_slots() × 3 values), and back.
  void wall_history_of(std::size_t i, double* out) const {
    for (std::size_t s = 0; s < wall_h.size(); ++s) out[s] = wall_h[s][i];
  }
  void set_wall_history(std::size_t i, const double* in) {
    for (std::size_t s = 0; s < wall_h.size(); ++s) wall_h[s][i] = in[s];
  }
};

}  // namespace silo::sim
