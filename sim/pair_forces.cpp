// Pair forces: one Hertz-Mindlin contact per listed pair into that pair's result line, then a
// sum per particle in partner-tag order (neighbor_list.h explains why: bitwise independence of
// thread count and memory order).
//
// The pair loop is written to vectorise: pairs that do not touch go through the same arithmetic
// with the overlap set to zero (every force term is then zero) and their history is cleared, so
// the loop has no branch. contact_model.h's branches are selects for the same reason. Blocks of
// pairs that held no contact at the last build (Idle, about a third) only look at the distances.
#include <algorithm>
#include <cmath>

#include "sim/engine.h"
#include "sim/vec8.h"

namespace silo::sim {

// For every listed pair (i, j), with n = (x_i - x_j)/|x_i - x_j| and delta = 2R - |x_i - x_j|:
//   F_i = hertz_mindlin(...) (F_j = -F_i),  torque term T = -(R - delta/2) (n x F_t) on both.
// The scenes are monodisperse: R* = R/2 and m* = m/2 for every pair (pair_k_).
//
// In blocks of kPairBlock pairs: (0) an Idle block's look at the distances; (1a) the two bodies'
// state from the particle-major copy (kinematics.h), one 8-wide difference and sum per pair and an
// 8 x 8 transpose per 8 pairs into small arrays on the stack (L1); (1b) the contact's geometry and
// kinematics; (2) the contact law with contiguous loads only; (3) the results transposed into one
// PairResult line per pair. One loop doing (1) and (2) needs more live values than there are
// vector registers, and spills.
//
// T is the working precision of the contact law: double (the reference), or float with
// model.precision = mixed (positions, velocities and the differences x_i - x_j stay double; the
// overlap is formed in double and rounded once; histories are stored in double).
namespace {
constexpr int kPairBlock = NeighborList::kPairBlock;
template <class T>
struct alignas(64) PairBlock {
  double rel[8][kPairBlock];   // x_i - x_j (3), v_i - v_j (3), w_i + w_j (x, y)
  double wz_sum[kPairBlock];   // w_i + w_j (z)
  T nx[kPairBlock], ny[kPairBlock], nz[kPairBlock], delta[kPairBlock];
  T vrx[kPairBlock], vry[kPairBlock], vrz[kPairBlock];
  T wrx[kPairBlock], wry[kPairBlock], wrz[kPairBlock];
  double out[8][kPairBlock];   // the PairResult fields, transposed into result lines at the end
};
}  // namespace

// Planar (model.dimension = 2d): every z component (n_z, v_z, w_x, w_y, xi_z) is zero and is
// given to the contact law as the constant 0. That saves their loads only: under IEEE rules the
// compiler may not drop x * 0 (it is NaN for x = inf), so the products are still computed.
void Engine::pair_forces() {
  const bool mixed = cfg_.precision == Precision::Mixed, planar = cfg_.dimension == Dimension::Strict2D;
  if (mixed)
    planar ? pair_forces_t<float, true>() : pair_forces_t<float, false>();
  else
    planar ? pair_forces_t<double, true>() : pair_forces_t<double, false>();
}

template <class T, bool Planar>
void Engine::pair_forces_t() {
  NeighborList& L = nl_;
  const ContactConstantsT<T> k(pair_k_);
  const double R = cfg_.radius_m();
  const T dt = static_cast<T>(cfg_.dt_s), Rt = static_cast<T>(R);
  const double rsum = 2.0 * R, rsum2 = rsum * rsum;
  const std::int64_t np = static_cast<std::int64_t>(L.pair_count());
  const std::int64_t nblocks = (np + kPairBlock - 1) / kPairBlock;
  const int n = static_cast<int>(p_.size());
  const double* __restrict x = p_.x.data(); const double* __restrict y = p_.y.data(); const double* __restrict z = p_.z.data();
  if (!kinematics_fresh_) write_kinematics();
  const Kinematics* __restrict kin = kinematics_.data();
  const double* __restrict wz = p_.wz.data();
  const std::int32_t* __restrict pi = L.pi.data(); const std::int32_t* __restrict pj = L.pj.data();
  double* __restrict hx = L.hx.data(); double* __restrict hy = L.hy.data(); double* __restrict hz = L.hz.data();
  PairResult* __restrict result = L.result.data();
  std::uint8_t* __restrict state = L.block_state.data();
#pragma omp parallel for schedule(static) if (n >= parallel_threshold_)
  for (std::int64_t blk = 0; blk < nblocks; ++blk) {
    PairBlock<T> b;
    const std::int64_t q0 = blk * kPairBlock;
    const int m = static_cast<int>(std::min<std::int64_t>(kPairBlock, np - q0));
    // 0. A block that held no contact at the build (neighbor_list.h): a look at the distances
    // first; with no contact now it has no force and no history (zeroed once).
    if (state[blk] != NeighborList::Full) {
      bool any_touch = false;
#pragma omp simd reduction(| : any_touch)
      for (int l = 0; l < m; ++l) {
        const int i = pi[q0 + l], j = pj[q0 + l];
        const double dx = x[i] - x[j], dy = y[i] - y[j], dz = z[i] - z[j];
        any_touch |= dx * dx + dy * dy + dz * dz < rsum2;
      }
      if (!any_touch) {
        if (state[blk] == NeighborList::IdleZero) continue;
        for (double* a : {hx, hy, hz}) std::fill_n(a + q0, m, 0.0);
        std::fill_n(result + q0, m, PairResult{});
        state[blk] = NeighborList::IdleZero;
        continue;
      }
      state[blk] = NeighborList::Idle;
    }
    // 1a. both bodies' state from the particle-major copy (kinematics.h): per pair one 8-wide
    // difference (x, v) and sum (w), then eight pairs at a time transposed into b.rel
    for (int g = 0; g < m; g += 8) {
      Vec8 e[8];
      for (int r = 0; r < 8; ++r) {
        const int l = std::min(g + r, m - 1);  // lanes past the block's end repeat its last pair
        const Kinematics& a = kin[pi[q0 + l]];
        const Kinematics& c = kin[pj[q0 + l]];
        Vec8 va, vc;
        load8(va, &a.x);
        load8(vc, &c.x);
        e[r] = SILO_SHUFFLE8(va - vc, va + vc, 0, 1, 2, 3, 4, 5, 14, 15);
        b.wz_sum[g + r] = wz[pi[q0 + l]] + wz[pj[q0 + l]];
      }
      transpose8(e);
      for (int c = 0; c < 8; ++c) store8(&b.rel[c][g], e[c]);
    }
    // 1b. geometry and kinematics; delta = 0 when not touching (every force term is then zero)
#pragma omp simd
    for (int l = 0; l < m; ++l) {
      const double dx = b.rel[0][l], dy = b.rel[1][l], dz = b.rel[2][l];
      const double r2 = dx * dx + dy * dy + dz * dz;
      const double r = std::sqrt(r2), inv_r = 1.0 / r;
      b.nx[l] = static_cast<T>(dx * inv_r);
      b.ny[l] = static_cast<T>(dy * inv_r);
      b.nz[l] = static_cast<T>(dz * inv_r);
      b.delta[l] = static_cast<T>(r2 < rsum2 ? rsum - r : 0.0);
      b.vrx[l] = static_cast<T>(b.rel[3][l]);
      b.vry[l] = static_cast<T>(b.rel[4][l]);
      b.vrz[l] = static_cast<T>(b.rel[5][l]);
      b.wrx[l] = static_cast<T>(R * b.rel[6][l]);
      b.wry[l] = static_cast<T>(R * b.rel[7][l]);
      b.wrz[l] = static_cast<T>(R * b.wz_sum[l]);
    }
    // 2. the contact law
#pragma omp simd
    for (int l = 0; l < m; ++l) {
      const std::int64_t q = q0 + l;
      const bool touch = b.delta[l] > T(0);
      const T zero(0);
      const ContactInputT<T> c{b.nx[l],
                               b.ny[l],
                               Planar ? zero : b.nz[l],
                               b.delta[l],
                               b.vrx[l],
                               b.vry[l],
                               Planar ? zero : b.vrz[l],
                               Planar ? zero : b.wrx[l],
                               Planar ? zero : b.wry[l],
                               b.wrz[l],
                               static_cast<T>(hx[q]),
                               static_cast<T>(hy[q]),
                               Planar ? zero : static_cast<T>(hz[q])};
      const ContactOutputT<T> o = hertz_mindlin_t<T>(k, c, dt);
      // Not touching: no force, and the history is dropped.
      hx[q] = touch ? o.hx : 0.0;
      hy[q] = touch ? o.hy : 0.0;
      hz[q] = touch ? o.hz : 0.0;
      b.out[0][l] = touch ? o.fx : 0.0;
      b.out[1][l] = touch ? o.fy : 0.0;
      b.out[2][l] = touch ? o.fz : 0.0;
      const T arm = Rt - T(0.5) * c.delta;
      b.out[3][l] = touch ? -(arm * o.cx) : 0.0;
      b.out[4][l] = touch ? -(arm * o.cy) : 0.0;
      b.out[5][l] = touch ? -(arm * o.cz) : 0.0;
      b.out[6][l] = T(0.5) * c.delta;
      b.out[7][l] = 0.0;
    }
    // 3. eight pairs at a time transposed into their result lines
    for (int g = 0; g < m; g += 8) {
      Vec8 r[8];
      for (int c = 0; c < 8; ++c) load8(r[c], &b.out[c][g]);
      transpose8(r);
      for (int l = 0; l < std::min(8, m - g); ++l) store8(&result[q0 + g + l].fx, r[l]);
    }
  }
  L.mark_active_idle_blocks();
}

template void Engine::pair_forces_t<double, false>();
template void Engine::pair_forces_t<double, true>();
template void Engine::pair_forces_t<float, false>();
template void Engine::pair_forces_t<float, true>();

// Per particle, in partner-tag order:  F_i = m g + sum_pairs (+-F_pair),  T_i = sum_pairs T_pair
// (the torque term has the same sign for both bodies of a pair). Over the busy entries only when
// none of the particle's other pairs has a force (neighbor_list.h: the same bits).
void Engine::gather_pair_forces(int begin, int end) {
  // Each entry adds side_sign * result line: (+-1, +-1, +-1) for the force, 1 for the torque, 0
  // for the rest. Lane by lane the same arithmetic, in the same order, as six scalar sums.
  const Vec8 side_sign[2] = {{1, 1, 1, 1, 1, 1, 0, 0}, {-1, -1, -1, 1, 1, 1, 0, 0}};
  const NeighborList& L = nl_;
  Particles& p = p_;
  // 0 - m g, not -(m g): +0 rather than -0 at G = 0 (so every sum starts at a value that adding a
  // zero term leaves unchanged, and the busy lists may leave such terms out)
  const double weight = 0.0 - p_.mass.front() * gravity_;
  const std::int32_t* __restrict start = L.gather_start.data();
  const std::int32_t* __restrict entries = L.gather_entry.data();
  const std::int32_t* __restrict busy_start = L.busy_start.data();
  const std::int32_t* __restrict busy = L.busy_entry.data();
  const std::uint8_t* __restrict sum_all = L.sum_all.data();
  const PairResult* __restrict result = L.result.data();
  for (int i = begin; i < end; ++i) {
    Vec8 sum = {0.0, weight, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    auto add = [&](int entry) __attribute__((always_inline)) {
      Vec8 line;
      load8(line, &result[entry >> 1].fx);
      sum += side_sign[entry & 1] * line;
    };
    if (sum_all[i])
      for (int e = start[i]; e < start[i + 1]; ++e) add(entries[e]);
    else
      for (int e = busy_start[i]; e < busy_start[i + 1]; ++e) add(busy[e]);
    p.fx[i] = sum[0]; p.fy[i] = sum[1]; p.fz[i] = sum[2];
    p.tx[i] = sum[3]; p.ty[i] = sum[4]; p.tz[i] = sum[5];
  }
}

}  // namespace silo::sim
