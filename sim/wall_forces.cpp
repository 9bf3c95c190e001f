// Wall forces. A wall is a body of the same material with infinite radius and mass: the same
// Hertz-Mindlin contact with R* = R_i, m* = m_i (wall_k_), v_r = v_i, w_r = R_i w_i, torque
// arm R_i, and a history slot per wall (Particles::wall_h).
//
// Two loops, because the walls are met at very different rates:
// - the front and back walls (quasi-2D): the gap between a sphere and them is 0.1 d, so nearly
//   every sphere touches one of them at every step. One vectorised loop over all particles
//   computes the contact with the nearer of the two (a sphere cannot touch both, depth >= d);
//   the farther wall's history is cleared. A sphere clear of both goes through the same
//   arithmetic with zero overlap, which gives zero force.
// - the wall list (sim/walls/wall_list.h: the side walls, the floor with the outlet corners and the
//   plug, a hopper's inclined walls): a few percent of the spheres, found at each neighbour build;
//   each wall gives the nearest surface point, and a bit per slot in wall_touch says which hold a history.
// Then the temporary settling drag F -= c m v, T -= c I w.
#include <algorithm>
#include <cmath>

#include "sim/engine.h"

namespace silo::sim {

// The per-particle pass, in blocks of particles so that each block's forces stay in L1 between
// the sum of its pair slots, its walls and the drag, and so that a step has one synchronisation
// point fewer per phase (each parallel loop ends in a barrier, costly on a loaded machine).
// Engine::step may have the pass go on, block by block, into the next step's kick and drift
// (the same arithmetic as a separate pass, with the forces still in L1 and one barrier fewer).
template <bool ThenFirstHalf>
void Engine::particle_pass(double* max_disp2, int* crossed_out) {
  const int n = static_cast<int>(p_.size());
  constexpr int kBlock = kParticleBlock;
  const int nblocks = (n + kBlock - 1) / kBlock;
  const bool mixed = cfg_.precision == Precision::Mixed, depth = geom_.has_depth_walls, drag = settle_damping_ > 0.0;
  const bool planar = cfg_.dimension == Dimension::Strict2D;
  double md2 = 0.0;
  int crossed = 0;
#pragma omp parallel for schedule(static) reduction(max : md2) reduction(| : crossed) if (n >= parallel_threshold_)
  for (int blk = 0; blk < nblocks; ++blk) {
    const int b = blk * kBlock, e = std::min(n, b + kBlock);
    gather_pair_forces(b, e);
    if (depth) {
      if (mixed)
        depth_wall_forces<float>(b, e);
      else
        depth_wall_forces<double>(b, e);
    }
    edge_wall_forces(b, e);
    if (drag) settling_drag(b, e);
    if constexpr (ThenFirstHalf) {
      if (planar)
        kick_drift_range<true, true>(b, e, md2, crossed);
      else
        kick_drift_range<false, true>(b, e, md2, crossed);
    }
  }
  if (max_disp2) *max_disp2 = md2;
  if (crossed_out) *crossed_out = crossed;
}

void Engine::particle_forces() { particle_pass<false>(nullptr, nullptr); }

bool Engine::particle_forces_then_first_half(double* max_disp2) {
  if (p_.size() == 0) {
    *max_disp2 = 0.0;
    return false;
  }
  int crossed = 0;
  kinematics_.resize(p_.size());
  particle_pass<true>(max_disp2, &crossed);
  kinematics_fresh_ = true;
  return crossed != 0;
}

// Front (z = 0) and back (z = depth) walls, nearer one per particle:
//   delta = R - z, n = +z   (z < depth/2)     delta = R - (depth - z), n = -z   (otherwise)
// The back wall's contact is the front wall's in the mirror image z -> -z, which flips v_z,
// w_x, w_y (w is an axial vector) and xi_z, and gives back F_z, tau_x, tau_y flipped: every
// contact is then one with n = +e_z (hertz_mindlin_flat_t; negation is exact, so this is the
// same arithmetic as with n = -e_z).
// T: the working precision of the contact law (float with model.precision = mixed; the gap to
// the wall is formed in double and rounded once).
template <class T>
void Engine::depth_wall_forces(int begin, int end) {
  const ContactConstantsT<T> k(wall_k_);
  const double R = cfg_.radius_m(), depth = geom_.depth, mid = 0.5 * geom_.depth;
  const T dt = static_cast<T>(cfg_.dt_s), Rt = static_cast<T>(R);
  Particles& p = p_;
  const double* __restrict z = p.z.data();
  const double* __restrict vx = p.vx.data(); const double* __restrict vy = p.vy.data(); const double* __restrict vz = p.vz.data();
  const double* __restrict wx = p.wx.data(); const double* __restrict wy = p.wy.data();
  double* __restrict fx = p.fx.data(); double* __restrict fy = p.fy.data(); double* __restrict fz = p.fz.data();
  double* __restrict tx = p.tx.data(); double* __restrict ty = p.ty.data();
  double* __restrict lo_x = p.wall_h[3 * kSlotFront].data();
  double* __restrict lo_y = p.wall_h[3 * kSlotFront + 1].data();
  double* __restrict lo_z = p.wall_h[3 * kSlotFront + 2].data();
  double* __restrict hi_x = p.wall_h[3 * kSlotBack].data();
  double* __restrict hi_y = p.wall_h[3 * kSlotBack + 1].data();
  double* __restrict hi_z = p.wall_h[3 * kSlotBack + 2].data();
#pragma omp simd
  for (int i = begin; i < end; ++i) {
    const bool lo = z[i] < mid;
    const double delta = lo ? R - z[i] : R - (depth - z[i]);
    const bool touch = delta > 0.0;
    const T mirror = lo ? T(1) : T(-1);  // the back wall's contact seen in the mirror
    const T wrx = Rt * static_cast<T>(wx[i]), wry = Rt * static_cast<T>(wy[i]);
    const T hz_in = static_cast<T>(lo ? lo_z[i] : hi_z[i]);
    const ContactInputT<T> c{T(0), T(0), T(1), static_cast<T>(touch ? delta : 0.0),
                             static_cast<T>(vx[i]), static_cast<T>(vy[i]), lo ? static_cast<T>(vz[i]) : -static_cast<T>(vz[i]),
                             lo ? wrx : -wrx, lo ? wry : -wry, T(0),
                             static_cast<T>(lo ? lo_x[i] : hi_x[i]), static_cast<T>(lo ? lo_y[i] : hi_y[i]),
                             lo ? hz_in : -hz_in};
    const ContactOutputT<T> o = hertz_mindlin_flat_t<T>(k, c, dt);
    // xi stays in the wall's plane: its z component is zero (stored as +0)
    const double kx = touch ? o.hx : T(0), ky = touch ? o.hy : T(0), kz = 0.0;
    lo_x[i] = lo ? kx : 0.0; lo_y[i] = lo ? ky : 0.0; lo_z[i] = lo ? kz : 0.0;
    hi_x[i] = lo ? 0.0 : kx; hi_y[i] = lo ? 0.0 : ky; hi_z[i] = lo ? 0.0 : kz;
    fx[i] += touch ? o.fx : 0.0;
    fy[i] += touch ? o.fy : 0.0;
    fz[i] += touch ? mirror * o.fz : 0.0;
    // tau = -R (n x F_t); its z component is zero for a flat wall
    tx[i] -= touch ? mirror * (Rt * o.cx) : T(0);
    ty[i] -= touch ? mirror * (Rt * o.cy) : T(0);
  }
}

template void Engine::depth_wall_forces<double>(int, int);
template void Engine::depth_wall_forces<float>(int, int);

// The particles that may meet a wall of the list before the next build: within R + skin of one now
// (none moves more than skin/2 between builds), or holding a history there.
void Engine::find_edge_candidates() {
  const double R = cfg_.radius_m(), reach = R + cfg_.skin_m;
  const std::uint8_t edge_bits = walls_.edge_bits();
  edge_candidates_.clear();
  for (int i = 0; i < static_cast<int>(p_.size()); ++i)
    if ((p_.wall_touch[i] & edge_bits) || walls_.within(p_.x[i], p_.y[i], reach, geom_.plug_closed)) edge_candidates_.push_back(i);
}

// The walls of the list, in their order, for the edge candidates among the particles [begin, end):
// each wall's nearest surface point gives the overlap delta = R − distance and the normal.
void Engine::edge_wall_forces(int begin, int end) {
  Particles& p = p_;
  const bool plug_closed = geom_.plug_closed;
  const ContactConstants k = wall_k_;
  const double dt = cfg_.dt_s, R = cfg_.radius_m();
  const std::size_t n_walls = walls_.size();
  const auto first = std::lower_bound(edge_candidates_.begin(), edge_candidates_.end(), begin);
  for (auto it = first; it != edge_candidates_.end() && *it < end; ++it) {
    const int i = *it;
    const double x = p.x[i], y = p.y[i];
    std::uint8_t mask = p.wall_touch[i];
    const bool had_history = (mask & walls_.edge_bits()) != 0;
    bool touching = false;
    double fx = 0, fy = 0, fz = 0, tx = 0, ty = 0, tz = 0;
    for (std::size_t w = 0; w < n_walls; ++w) {
      const int slot = walls_.slot(w);
      const WallPoint np = walls_.nearest(w, x, y, plug_closed);
      const double delta = R - np.distance;
      const std::uint8_t bit = static_cast<std::uint8_t>(1u << slot);
      if (delta <= 0.0) {
        if (mask & bit) {
          p.wall_h[3 * slot][i] = p.wall_h[3 * slot + 1][i] = p.wall_h[3 * slot + 2][i] = 0.0;
          mask &= static_cast<std::uint8_t>(~bit);
        }
        continue;
      }
      mask |= bit;
      touching = true;
      double h[3] = {p.wall_h[3 * slot][i], p.wall_h[3 * slot + 1][i], p.wall_h[3 * slot + 2][i]};
      const ContactInput c{np.nx, np.ny, 0.0, delta, p.vx[i], p.vy[i], p.vz[i], R * p.wx[i], R * p.wy[i], R * p.wz[i]};
      const ContactOutput o = hertz_mindlin(k, c, dt, h);
      p.wall_h[3 * slot][i] = h[0];
      p.wall_h[3 * slot + 1][i] = h[1];
      p.wall_h[3 * slot + 2][i] = h[2];
      fx += o.fx; fy += o.fy; fz += o.fz;
      tx -= R * o.cx; ty -= R * o.cy; tz -= R * o.cz;
    }
    if (!had_history && !touching) continue;  // nothing to add (and −0 forces stay −0)
    p.wall_touch[i] = mask;
    p.fx[i] += fx; p.fy[i] += fy; p.fz[i] += fz;
    p.tx[i] += tx; p.ty[i] += ty; p.tz[i] += tz;
  }
}

// The temporary settling drag:  F -= c m v,  T -= c I w  (I = 2/5 m R^2).
void Engine::settling_drag(int begin, int end) {
  Particles& p = p_;
  const double R = cfg_.radius_m(), m = p_.mass.empty() ? 0.0 : p_.mass[0], I = 0.4 * m * R * R;
  const double cm = settle_damping_ * m, ci = settle_damping_ * I;
#pragma omp simd
  for (int i = begin; i < end; ++i) {
    p.fx[i] -= cm * p.vx[i]; p.fy[i] -= cm * p.vy[i]; p.fz[i] -= cm * p.vz[i];
    p.tx[i] -= ci * p.wx[i]; p.ty[i] -= ci * p.wy[i]; p.tz[i] -= ci * p.wz[i];
  }
}

}  // namespace silo::sim
