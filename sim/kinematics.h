// A particle-major copy of each particle's position, velocity and spin, for the pair kernel.
//
// Why: the pair kernel needs (x, v, w) of both bodies of every pair. From the structure of
// arrays in Particles that is 18 separate loads per pair (9 arrays, 2 bodies), which the vector
// loop does one element at a time. From this copy it is two 8-wide loads per pair, a subtraction
// and an addition, and an 8 x 8 transpose per 8 pairs back to the structure of arrays the
// contact law wants (the same arithmetic, so the same bits).
//
// Layout per particle (64 bytes, one line): x y z vx vy vz wx wy. w_z stays in Particles::wz.
// The integrator writes the copy in the pass that moves the particles (kick_drift_range); every
// other change to x, v or w marks it stale, and the pair kernel then rewrites it first. The
// 8-wide loads and the transpose are in vec8.h.
#pragma once

namespace silo::sim {

struct alignas(64) Kinematics {
  double x, y, z, vx, vy, vz, wx, wy;   // one 8-wide vector, one cache line
};
static_assert(sizeof(Kinematics) == 64);

}  // namespace silo::sim
