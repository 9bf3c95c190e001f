// The particle-major copy of (x, v, w) that the pair kernel loads (kinematics.h): written for a
// block of particles by the pass that moves them (kick_drift_range), or whole when it is stale.
#include <algorithm>

#include "sim/engine.h"
#include "sim/vec8.h"

namespace silo::sim {

// The particle-major copy of (x, v, w), rewritten from the structure of arrays.
void Engine::write_kinematics() {
  const int n = static_cast<int>(p_.size());
  kinematics_.resize(n);
#pragma omp parallel for schedule(static) if (n >= parallel_threshold_)
  for (int blk = 0; blk < (n + kParticleBlock - 1) / kParticleBlock; ++blk)
    write_kinematics_range(blk * kParticleBlock, std::min(n, (blk + 1) * kParticleBlock));
  kinematics_fresh_ = true;
}

// Particles [begin, end): eight at a time as an 8 x 8 transpose of the arrays x .. wy.
void Engine::write_kinematics_range(int begin, int end) {
  const Particles& p = p_;
  Kinematics* __restrict kin = kinematics_.data();
  const double* rows[8] = {p.x.data(), p.y.data(), p.z.data(), p.vx.data(), p.vy.data(), p.vz.data(), p.wx.data(), p.wy.data()};
  int i = begin;
  for (; i + 8 <= end; i += 8) {
    Vec8 r[8];
    for (int c = 0; c < 8; ++c) load8(r[c], rows[c] + i);
    transpose8(r);
    for (int k = 0; k < 8; ++k) store8(&kin[i + k].x, r[k]);
  }
  for (; i < end; ++i) kin[i] = Kinematics{p.x[i], p.y[i], p.z[i], p.vx[i], p.vy[i], p.vz[i], p.wx[i], p.wy[i]};
}

}  // namespace silo::sim
