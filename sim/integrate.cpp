// Velocity Verlet as LAMMPS fix nve/sphere, for one radius and one mass (the scenes are
// monodisperse, so 1/m and 1/I are constants and the loops are pure streams).
#include <algorithm>

#include "sim/engine.h"

namespace silo::sim {
namespace {

struct KickConstants {
  double im, ii;  // dt/2 / m,  dt/2 / I  with I = 2/5 m R^2
};

KickConstants kick_constants(const SimConfig& cfg, double mass) {
  const double dtf = 0.5 * cfg.dt_s, R = cfg.radius_m();
  return {dtf / mass, dtf / (0.4 * mass * R * R)};
}

}  // namespace

// Half kick and drift:  v += dt/2 F/m,  w += dt/2 T/I,  x += dt v  (kicked twice when the last
// half kick of the previous step is folded in: (v + a) + a, the same arithmetic as two passes,
// in one sweep), for the particles [begin, end). Also the largest displacement since the last
// build (skin criterion, into md2) and whether a particle fell below the exit plane (into
// crossed). Templated so that each loop is branch-free.
template <bool Planar, bool Twice>
void Engine::kick_drift_range(int begin, int end, double& md2_out, int& crossed_out) {
  const double dt = cfg_.dt_s, exit_y = geom_.exit_y;
  const KickConstants kc = kick_constants(cfg_, p_.mass.front());
  double md2 = md2_out;
  int crossed = crossed_out;
  Particles& p = p_;
  double* __restrict x = p.x.data(); double* __restrict y = p.y.data(); double* __restrict z = p.z.data();
  double* __restrict vx = p.vx.data(); double* __restrict vy = p.vy.data(); double* __restrict vz = p.vz.data();
  double* __restrict wx = p.wx.data(); double* __restrict wy = p.wy.data(); double* __restrict wz = p.wz.data();
  const double* __restrict fx = p.fx.data(); const double* __restrict fy = p.fy.data(); const double* __restrict fz = p.fz.data();
  const double* __restrict tx = p.tx.data(); const double* __restrict ty = p.ty.data(); const double* __restrict tz = p.tz.data();
  const double* __restrict x0 = nl_.x0.data(); const double* __restrict y0 = nl_.y0.data(); const double* __restrict z0 = nl_.z0.data();
#pragma omp simd reduction(max : md2) reduction(| : crossed)
  for (int i = begin; i < end; ++i) {
    const double ax = kc.im * fx[i], ay = kc.im * fy[i], az = kc.ii * tz[i];
    vx[i] = Twice ? (vx[i] + ax) + ax : vx[i] + ax;
    vy[i] = Twice ? (vy[i] + ay) + ay : vy[i] + ay;
    wz[i] = Twice ? (wz[i] + az) + az : wz[i] + az;
    if constexpr (!Planar) {
      const double bz = kc.im * fz[i], bx = kc.ii * tx[i], by = kc.ii * ty[i];
      vz[i] = Twice ? (vz[i] + bz) + bz : vz[i] + bz;
      wx[i] = Twice ? (wx[i] + bx) + bx : wx[i] + bx;
      wy[i] = Twice ? (wy[i] + by) + by : wy[i] + by;
      z[i] += dt * vz[i];
    }
    x[i] += dt * vx[i];
    y[i] += dt * vy[i];
    const double dx = x[i] - x0[i], dy = y[i] - y0[i], dz = Planar ? 0.0 : z[i] - z0[i];
    md2 = std::max(md2, dx * dx + dy * dy + dz * dz);
    crossed |= y[i] < exit_y;
  }
  md2_out = md2;
  crossed_out = crossed;
  write_kinematics_range(begin, end);  // the pair kernel's copy, while the block is in L1
}

template void Engine::kick_drift_range<true, true>(int, int, double&, int&);
template void Engine::kick_drift_range<false, true>(int, int, double&, int&);

template <bool Planar, bool Twice>
bool Engine::kick_drift(double* max_disp2) {
  const int n = static_cast<int>(p_.size());
  const int nblocks = (n + kParticleBlock - 1) / kParticleBlock;
  double md2 = 0.0;
  int crossed = 0;
  kinematics_.resize(n);
#pragma omp parallel for schedule(static) reduction(max : md2) reduction(| : crossed) if (n >= parallel_threshold_)
  for (int blk = 0; blk < nblocks; ++blk)
    kick_drift_range<Planar, Twice>(blk * kParticleBlock, std::min(n, (blk + 1) * kParticleBlock), md2, crossed);
  kinematics_fresh_ = true;
  *max_disp2 = md2;
  return crossed != 0;
}

bool Engine::first_half(double* max_disp2, bool finish_previous) {
  if (p_.size() == 0) {
    *max_disp2 = 0.0;
    return false;
  }
  const bool planar = cfg_.dimension == Dimension::Strict2D;
  if (planar) return finish_previous ? kick_drift<true, true>(max_disp2) : kick_drift<true, false>(max_disp2);
  return finish_previous ? kick_drift<false, true>(max_disp2) : kick_drift<false, false>(max_disp2);
}

// Second half kick:  v += dt/2 F/m,  w += dt/2 T/I.
void Engine::second_half() {
  const int n = static_cast<int>(p_.size());
  if (n == 0) return;
  const KickConstants kc = kick_constants(cfg_, p_.mass.front());
  const bool planar = cfg_.dimension == Dimension::Strict2D;
  Particles& p = p_;
  kinematics_fresh_ = false;
#pragma omp parallel for simd schedule(static) if (n >= parallel_threshold_)
  for (int i = 0; i < n; ++i) {
    p.vx[i] += kc.im * p.fx[i];
    p.vy[i] += kc.im * p.fy[i];
    p.wz[i] += kc.ii * p.tz[i];
    if (!planar) {
      p.vz[i] += kc.im * p.fz[i];
      p.wx[i] += kc.ii * p.tx[i];
      p.wy[i] += kc.ii * p.ty[i];
    }
  }
}

}  // namespace silo::sim
