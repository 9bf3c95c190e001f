#include "sim/engine.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

#include "sim/init_particles.h"
#include "sim/validate.h"

namespace silo::sim {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }


}  // namespace

double Engine::rayleigh_time_s(const SimConfig& c) {
  const double G_s = c.youngs_modulus_pa / (2.0 * (1.0 + c.poisson_ratio));
  return M_PI * c.radius_m() * std::sqrt(c.density_kg_per_m3 / G_s) / (0.1631 * c.poisson_ratio + 0.8766);
}
double Engine::max_stable_dt_s(const SimConfig& c) { return 0.2 * rayleigh_time_s(c); }

Engine::Engine(const SimConfig& cfg) : cfg_(cfg) {
  throw_if_invalid(cfg_);
  setup_geometry();
  rng_state_ = cfg_.seed;
  SplitMix64 rng{rng_state_};
  silo::sim::create_particles(cfg_, rng, p_);
  rng_state_ = rng.state;
  max_tag_ = static_cast<std::int32_t>(p_.size());
  rebuild();
  refresh_forces();
}

Engine::Engine(const SimConfig& cfg, const Checkpoint& cp) : cfg_(cfg) {
  throw_if_invalid(cfg_);
  setup_geometry();
  geom_.plug_closed = !cp.outlet_open;
  step_ = cp.step;
  time_ = cp.time_s;
  rng_state_ = cp.rng_state;
  const std::size_t n = cp.tag.size();
  p_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    p_.tag[k] = cp.tag[k];
    p_.radius[k] = cp.radius[k];
    p_.mass[k] = cfg_.density_kg_per_m3 * 4.0 / 3.0 * M_PI * std::pow(cp.radius[k], 3);
    p_.x[k] = cp.x[k]; p_.y[k] = cp.y[k]; p_.z[k] = cp.z[k];
    p_.vx[k] = cp.vx[k]; p_.vy[k] = cp.vy[k]; p_.vz[k] = cp.vz[k];
    p_.wx[k] = cp.wx[k]; p_.wy[k] = cp.wy[k]; p_.wz[k] = cp.wz[k];
    p_.fx[k] = cp.fx[k]; p_.fy[k] = cp.fy[k]; p_.fz[k] = cp.fz[k];
    p_.tx[k] = cp.tx[k]; p_.ty[k] = cp.ty[k]; p_.tz[k] = cp.tz[k];
    max_tag_ = std::max(max_tag_, cp.tag[k] + 1);
  }
  p_.wall_history = cp.wall_history;
  for (std::size_t k = 0; k < n; ++k)
    for (int slot = 0; slot < kWallSlots; ++slot) {
      const double* h = &p_.wall_history[(k * kWallSlots + slot) * 3];
      if (h[0] != 0.0 || h[1] != 0.0 || h[2] != 0.0) p_.wall_touch[k] |= static_cast<std::uint8_t>(1u << slot);
    }
  for (std::size_t e = 0; e < cp.exit_tag.size(); ++e) {
    exits_.push_back({cp.exit_tag[e], cp.exit_time_s[e]});
    max_tag_ = std::max(max_tag_, cp.exit_tag[e] + 1);
  }
  // Seed the list with the stored histories; build() carries them over by tag.
  nl_.tag_i = cp.pair_tag_a;
  nl_.tag_j = cp.pair_tag_b;
  nl_.pi.assign(cp.pair_tag_a.size(), 0);
  nl_.pj.assign(cp.pair_tag_a.size(), 0);
  nl_.hx.resize(cp.pair_tag_a.size());
  nl_.hy.resize(cp.pair_tag_a.size());
  nl_.hz.resize(cp.pair_tag_a.size());
  for (std::size_t k = 0; k < cp.pair_tag_a.size(); ++k) {
    nl_.hx[k] = cp.pair_history[3 * k];
    nl_.hy[k] = cp.pair_history[3 * k + 1];
    nl_.hz[k] = cp.pair_history[3 * k + 2];
  }
  rebuild();
  // Forces and torques of the last step come from the checkpoint (velocity Verlet needs them),
  // but the per-pair slots are refreshed so snapshots see the contacts.
  const Particles saved = p_;
  refresh_forces();
  p_ = saved;
}

// Forces at the current state without advancing the contact histories (as LAMMPS's setup
// force evaluation does).
void Engine::refresh_forces() {
  const std::vector<double> hx = nl_.hx, hy = nl_.hy, hz = nl_.hz, wh = p_.wall_history;
  const std::vector<std::uint8_t> touching = nl_.touching, wall_touch = p_.wall_touch;
  compute_forces();
  nl_.hx = hx;
  nl_.hy = hy;
  nl_.hz = hz;
  nl_.touching = touching;
  p_.wall_history = wh;
  p_.wall_touch = wall_touch;
}

void Engine::setup_geometry() {
  if (cfg_.threads > 0) omp_set_num_threads(cfg_.threads);
  geom_.width = cfg_.width_m;
  geom_.height = cfg_.height_m;
  geom_.depth = cfg_.depth_m;
  geom_.outlet_left = 0.5 * (cfg_.width_m - cfg_.outlet_width_m);
  geom_.outlet_right = 0.5 * (cfg_.width_m + cfg_.outlet_width_m);
  geom_.plug_closed = true;
  geom_.has_depth_walls = cfg_.dimension == Dimension::Quasi2D;
  geom_.exit_y = -cfg_.diameter_m;
  set_youngs_modulus(cfg_.youngs_modulus_pa);
  gravity_ = cfg_.gravity_m_per_s2();
  sort_every_ = cfg_.sort_every_rebuilds;
  cutoff_ = cfg_.diameter_m + cfg_.skin_m;
  grid_.setup(0.0, cfg_.width_m, geom_.exit_y - cfg_.diameter_m, cfg_.height_m + cfg_.diameter_m, cutoff_);
}

void Engine::set_gravity_g(double g) {
  cfg_.gravity_g = g;
  gravity_ = cfg_.gravity_m_per_s2();
}

void Engine::set_youngs_modulus(double E) {
  cfg_.youngs_modulus_pa = E;
  mat_ = make_material(cfg_.youngs_modulus_pa, cfg_.poisson_ratio, cfg_.restitution, cfg_.friction);
  const double R = cfg_.radius_m(), m = cfg_.density_kg_per_m3 * 4.0 / 3.0 * M_PI * R * R * R;
  pair_k_ = make_contact_constants(mat_, 0.5 * R, 0.5 * m);  // two equal spheres: R* = R/2, m* = m/2
  wall_k_ = make_contact_constants(mat_, R, m);              // a wall: R* = R, m* = m
}

void Engine::open_outlet() { geom_.plug_closed = false; }

void Engine::reset_clock() {
  time_ = 0.0;
  step_ = 0;
}

// ---------------------------------------------------------------------------------------------
// The step
void Engine::step(int n) {
  if (cfg_.threads > 0) omp_set_num_threads(cfg_.threads);
  for (int s = 0; s < n; ++s) {
    auto t0 = Clock::now();
    double max_disp2 = 0.0;
    // The last half kick of the previous step is done here, in the same pass as this step's
    // first half kick and drift (the same arithmetic as two separate passes, one memory sweep).
    const bool crossed = first_half(&max_disp2, s > 0);
    auto t1 = Clock::now();
    times_.integration_s += std::chrono::duration<double>(t1 - t0).count();
    const double half_skin = 0.5 * cfg_.skin_m;
    if (crossed || max_disp2 > half_skin * half_skin) rebuild();
    auto t2 = Clock::now();
    times_.neighbours_s += std::chrono::duration<double>(t2 - t1).count();
    pair_forces();
    gather_pair_forces();
    auto t3 = Clock::now();
    times_.contacts_s += std::chrono::duration<double>(t3 - t2).count();
    wall_forces();
    auto t4 = Clock::now();
    times_.walls_s += std::chrono::duration<double>(t4 - t3).count();
    if (s == n - 1) second_half();
    ++step_;
    time_ += cfg_.dt_s;
    auto t5 = Clock::now();
    times_.integration_s += std::chrono::duration<double>(t5 - t4).count();
    if (step_ % kCheckInterval == 0) {
      check_state();
      times_.checks_s += seconds_since(t5);
    }
  }
}

void Engine::compute_forces() {
  pair_forces();
  gather_pair_forces();
  wall_forces();
}

// Half kick and drift:  v += dt/2 F/m,  w += dt/2 T/I (I = 2/5 m R^2),  x += dt v.
// Also the largest displacement since the last build (skin criterion) and whether a particle
// fell below the exit plane.
bool Engine::first_half(double* max_disp2, bool finish_previous) {
  const int n = static_cast<int>(p_.size());
  const double dt = cfg_.dt_s, dtf = 0.5 * cfg_.dt_s;
  const double exit_y = geom_.exit_y;
  const bool planar = cfg_.dimension == Dimension::Strict2D;
  double md2 = 0.0;
  int crossed = 0;
  Particles& p = p_;
  const double* x0 = nl_.x0.data();
  const double* y0 = nl_.y0.data();
  const double* z0 = nl_.z0.data();
#pragma omp parallel for schedule(static) reduction(max : md2) reduction(| : crossed) if (n >= parallel_threshold_)
  for (int i = 0; i < n; ++i) {
    const double im = dtf / p.mass[i];
    const double ii = dtf / (0.4 * p.mass[i] * p.radius[i] * p.radius[i]);
    const int kicks = finish_previous ? 2 : 1;
    for (int k = 0; k < kicks; ++k) {
      p.vx[i] += im * p.fx[i];
      p.vy[i] += im * p.fy[i];
      p.wz[i] += ii * p.tz[i];
      if (!planar) {
        p.vz[i] += im * p.fz[i];
        p.wx[i] += ii * p.tx[i];
        p.wy[i] += ii * p.ty[i];
      }
    }
    p.x[i] += dt * p.vx[i];
    p.y[i] += dt * p.vy[i];
    if (!planar) p.z[i] += dt * p.vz[i];
    const double dx = p.x[i] - x0[i], dy = p.y[i] - y0[i], dz = p.z[i] - z0[i];
    md2 = std::max(md2, dx * dx + dy * dy + dz * dz);
    crossed |= p.y[i] < exit_y;
  }
  *max_disp2 = md2;
  return crossed != 0;
}

// Second half kick:  v += dt/2 F/m,  w += dt/2 T/I.
void Engine::second_half() {
  const int n = static_cast<int>(p_.size());
  const double dtf = 0.5 * cfg_.dt_s;
  const bool planar = cfg_.dimension == Dimension::Strict2D;
  Particles& p = p_;
#pragma omp parallel for schedule(static) if (n >= parallel_threshold_)
  for (int i = 0; i < n; ++i) {
    const double im = dtf / p.mass[i];
    const double ii = dtf / (0.4 * p.mass[i] * p.radius[i] * p.radius[i]);
    p.vx[i] += im * p.fx[i];
    p.vy[i] += im * p.fy[i];
    p.wz[i] += ii * p.tz[i];
    if (!planar) {
      p.vz[i] += im * p.fz[i];
      p.wx[i] += ii * p.tx[i];
      p.wy[i] += ii * p.ty[i];
    }
  }
}

// Remove particles below the exit plane, re-sort for locality now and then, rebuild the list.
void Engine::rebuild() {
  const int n = static_cast<int>(p_.size());
  std::vector<std::int32_t> order;
  order.reserve(n);
  bool removed = false;
  for (int i = 0; i < n; ++i) {
    if (p_.y[i] < geom_.exit_y) {
      removed = true;
      continue;
    }
    order.push_back(i);
  }
  if (removed) {
    // Exit times in tag order within this step, so the record does not depend on memory order.
    std::vector<std::int32_t> gone;
    for (int i = 0; i < n; ++i)
      if (p_.y[i] < geom_.exit_y) gone.push_back(p_.tag[i]);
    std::sort(gone.begin(), gone.end());
    for (auto t : gone) exits_.push_back({t, time_ + cfg_.dt_s});
  }
  const bool sort_now = sort_every_ > 0 && nl_.builds % sort_every_ == 0;
  if (sort_now) {
    // Spatial sort: by cell of the grid, stable in the current order.
    std::vector<std::int32_t> cell(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) cell[k] = grid_.cell_of(p_.x[order[k]], p_.y[order[k]]);
    std::vector<std::int32_t> idx(order.size());
    std::iota(idx.begin(), idx.end(), 0);
    std::stable_sort(idx.begin(), idx.end(), [&](std::int32_t a, std::int32_t b) { return cell[a] < cell[b]; });
    std::vector<std::int32_t> sorted(order.size());
    for (std::size_t k = 0; k < idx.size(); ++k) sorted[k] = order[idx[k]];
    order.swap(sorted);
  }
  if (removed || sort_now) p_.gather(order);
  nl_.build(p_, grid_, cutoff_, max_tag_);
}

// ---------------------------------------------------------------------------------------------
// Pair forces, one per listed pair into its slot (contact_model.h has the equations).
// The scenes are monodisperse: R* = R/2 and m* = m/2 for every pair (pair_k_).
void Engine::pair_forces() {
  NeighborList& L = nl_;
  const Particles& p = p_;
  const ContactConstants k = pair_k_;
  const double dt = cfg_.dt_s, R = cfg_.radius_m();
  const double rsum = 2.0 * R, rsum2 = rsum * rsum;
  const std::int64_t np = static_cast<std::int64_t>(L.pair_count());
  const int n = static_cast<int>(p_.size());
#pragma omp parallel for schedule(static) if (n >= parallel_threshold_)
  for (std::int64_t q = 0; q < np; ++q) {
    const int i = L.pi[q], j = L.pj[q];
    const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j], dz = p.z[i] - p.z[j];
    const double r2 = dx * dx + dy * dy + dz * dz;
    if (r2 >= rsum2) {
      // Not touching: no force, and the history is dropped (slots written only on separation).
      if (L.touching[q]) {
        L.touching[q] = 0;
        L.hx[q] = L.hy[q] = L.hz[q] = 0.0;
        L.pfx[q] = L.pfy[q] = L.pfz[q] = 0.0;
        L.pcx[q] = L.pcy[q] = L.pcz[q] = 0.0;
        L.phalf_delta[q] = 0.0;
      }
      continue;
    }
    L.touching[q] = 1;
    const double r = std::sqrt(r2), inv_r = 1.0 / r;
    ContactInput c;
    c.nx = dx * inv_r;
    c.ny = dy * inv_r;
    c.nz = dz * inv_r;
    c.delta = rsum - r;
    c.vrx = p.vx[i] - p.vx[j];
    c.vry = p.vy[i] - p.vy[j];
    c.vrz = p.vz[i] - p.vz[j];
    c.wrx = R * (p.wx[i] + p.wx[j]);
    c.wry = R * (p.wy[i] + p.wy[j]);
    c.wrz = R * (p.wz[i] + p.wz[j]);
    double h[3] = {L.hx[q], L.hy[q], L.hz[q]};
    const ContactOutput o = hertz_mindlin(k, c, dt, h);
    L.hx[q] = h[0];
    L.hy[q] = h[1];
    L.hz[q] = h[2];
    L.pfx[q] = o.fx;
    L.pfy[q] = o.fy;
    L.pfz[q] = o.fz;
    L.pcx[q] = o.cx;
    L.pcy[q] = o.cy;
    L.pcz[q] = o.cz;
    L.phalf_delta[q] = 0.5 * c.delta;
  }
}

// Per particle, in partner-tag order:  F_i = m g + sum_pairs (+-F_pair),
// T_i = -sum_pairs (R_i - delta/2) (n x F_t)  (the same sign for both bodies of a pair).
void Engine::gather_pair_forces() {
  const NeighborList& L = nl_;
  Particles& p = p_;
  const int n = static_cast<int>(p_.size());
  const double g = gravity_;
#pragma omp parallel for schedule(static) if (n >= parallel_threshold_)
  for (int i = 0; i < n; ++i) {
    double fx = 0.0, fy = -p.mass[i] * g, fz = 0.0, tx = 0.0, ty = 0.0, tz = 0.0;
    const double R = p.radius[i];
    for (int e = L.gather_start[i]; e < L.gather_start[i + 1]; ++e) {
      const int entry = L.gather_entry[e];
      const int k = entry >> 1;
      const double sign = (entry & 1) ? -1.0 : 1.0;
      fx += sign * L.pfx[k];
      fy += sign * L.pfy[k];
      fz += sign * L.pfz[k];
      const double arm = R - L.phalf_delta[k];
      tx -= arm * L.pcx[k];
      ty -= arm * L.pcy[k];
      tz -= arm * L.pcz[k];
    }
    p.fx[i] = fx; p.fy[i] = fy; p.fz[i] = fz;
    p.tx[i] = tx; p.ty[i] = ty; p.tz[i] = tz;
  }
}

// Walls: the same contact with R* = R_i, m* = m_i (wall_k_), v_r = v_i, w_r = R_i w_i, torque
// arm R_i; each wall keeps its own history slot, and a bit in wall_touch says which slots hold one,
// so a particle clear of every wall costs a few comparisons. Then the temporary settling drag
// F -= c m v, T -= c I w.
void Engine::wall_forces() {
  Particles& p = p_;
  const SiloGeometry g = geom_;
  const ContactConstants k = wall_k_;
  const double dt = cfg_.dt_s, drag = settle_damping_, R = cfg_.radius_m();
  const double m = p_.mass.empty() ? 0.0 : p_.mass[0], I = 0.4 * m * R * R;
  const int n = static_cast<int>(p_.size());
#pragma omp parallel for schedule(static) if (n >= parallel_threshold_)
  for (int i = 0; i < n; ++i) {
    const double x = p.x[i], y = p.y[i], z = p.z[i];
    const double d_xlo = R - x, d_xhi = R - (g.width - x);
    const double d_zlo = g.has_depth_walls ? R - z : -1.0, d_zhi = g.has_depth_walls ? R - (g.depth - z) : -1.0;
    const bool near_bottom = y < R;
    std::uint8_t mask = p.wall_touch[i];
    if (mask == 0 && d_xlo <= 0 && d_xhi <= 0 && d_zlo <= 0 && d_zhi <= 0 && !near_bottom) {
      if (drag > 0.0) {
        p.fx[i] -= drag * m * p.vx[i]; p.fy[i] -= drag * m * p.vy[i]; p.fz[i] -= drag * m * p.vz[i];
        p.tx[i] -= drag * I * p.wx[i]; p.ty[i] -= drag * I * p.wy[i]; p.tz[i] -= drag * I * p.wz[i];
      }
      continue;
    }
    double* hist = &p.wall_history[static_cast<std::size_t>(i) * kWallSlots * 3];
    double fx = 0, fy = 0, fz = 0, tx = 0, ty = 0, tz = 0;
    auto contact = [&](int slot, double delta, double nx, double ny, double nz) [[gnu::always_inline]] {
      double* h = hist + 3 * slot;
      const std::uint8_t bit = static_cast<std::uint8_t>(1u << slot);
      if (delta <= 0.0) {
        if (mask & bit) {
          h[0] = h[1] = h[2] = 0.0;
          mask &= static_cast<std::uint8_t>(~bit);
        }
        return;
      }
      mask |= bit;
      const ContactInput c{nx, ny, nz, delta, p.vx[i], p.vy[i], p.vz[i], R * p.wx[i], R * p.wy[i], R * p.wz[i]};
      const ContactOutput o = hertz_mindlin(k, c, dt, h);
      fx += o.fx; fy += o.fy; fz += o.fz;
      tx -= R * o.cx; ty -= R * o.cy; tz -= R * o.cz;
    };
    contact(kWallXLo, d_xlo, 1.0, 0.0, 0.0);
    contact(kWallXHi, d_xhi, -1.0, 0.0, 0.0);
    contact(kWallZLo, d_zlo, 0.0, 0.0, 1.0);
    contact(kWallZHi, d_zhi, 0.0, 0.0, -1.0);
    if (near_bottom) {
      const BottomContact b = closest_bottom(g, x, y);
      contact(kWallBottom, R - b.distance, b.nx, b.ny, 0.0);
    } else {
      contact(kWallBottom, -1.0, 0.0, 1.0, 0.0);
    }
    p.wall_touch[i] = mask;
    if (drag > 0.0) {
      fx -= drag * m * p.vx[i]; fy -= drag * m * p.vy[i]; fz -= drag * m * p.vz[i];
      tx -= drag * I * p.wx[i]; ty -= drag * I * p.wy[i]; tz -= drag * I * p.wz[i];
    }
    p.fx[i] += fx; p.fy[i] += fy; p.fz[i] += fz;
    p.tx[i] += tx; p.ty[i] += ty; p.tz[i] += tz;
  }
}

}  // namespace silo::sim
