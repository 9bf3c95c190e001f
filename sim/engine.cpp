#include "sim/engine.h"

#include "sim/checkpoint_check.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <sstream>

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
  p_.set_wall_slots(walls_.slots());
  silo::sim::create_particles(cfg_, walls_, rng, p_);
  rng_state_ = rng.state;
  max_tag_ = static_cast<std::int32_t>(p_.size());
  rebuild();
  refresh_forces();
}

Engine::Engine(const SimConfig& cfg, const Checkpoint& cp) : cfg_(cfg) {
  throw_if_invalid(cfg_);
  // Everything below indexes with the checkpoint's sizes, tags and pair references (checkpoint_check.h).
  if (const std::string problem = checkpoint_problem(cp, cfg_); !problem.empty()) throw SimError(problem);
  setup_geometry();
  geom_.plug_closed = !cp.outlet_open;
  step_ = cp.step;
  time_ = cp.time_s;
  rng_state_ = cp.rng_state;
  const std::size_t n = cp.tag.size();
  // The kernels use one radius and one mass (the scene's d/2): a checkpoint of other radii is refused.
  const double r0 = cfg_.radius_m();
  for (std::size_t k = 0; k < n && k < cp.radius.size(); ++k)
    if (!(std::abs(cp.radius[k] - r0) <= 1e-12 * r0)) {
      char msg[256];
      std::snprintf(msg, sizeof msg,
                    "checkpoint: particle %lld has radius %.17g m but the scene's is %.17g m (d/2); the engine uses one radius and one mass",
                    static_cast<long long>(cp.tag[k]), cp.radius[k], r0);
      throw SimError(msg);
    }
  p_.set_wall_slots(walls_.slots());
  p_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    p_.tag[k] = cp.tag[k];
    for (const CheckpointParticleField& field : kCheckpointParticleFields) (p_.*field.particles)[k] = (cp.*field.member)[k];
    p_.mass[k] = cfg_.density_kg_per_m3 * 4.0 / 3.0 * M_PI * std::pow(cp.radius[k], 3);
    max_tag_ = std::max(max_tag_, cp.tag[k] + 1);
  }
  // Wall histories by wall id: the checkpoint's slot s goes to the engine's slot of the same wall
  // (checkpoint_problem has checked that the scene has each wall the checkpoint names).
  const std::vector<std::string> cp_ids = cp.wall_ids.empty() ? flat_silo_wall_ids() : cp.wall_ids;
  const int cp_slots = static_cast<int>(cp_ids.size());
  std::vector<int> to_slot(cp_ids.size());
  for (std::size_t s = 0; s < cp_ids.size(); ++s)
    to_slot[s] = static_cast<int>(std::find(walls_.slot_ids().begin(), walls_.slot_ids().end(), cp_ids[s]) - walls_.slot_ids().begin());
  for (std::size_t k = 0; k < n; ++k) {
    const double* h = &cp.wall_history[k * cp_slots * 3];
    for (int s = 0; s < cp_slots; ++s) {
      const int slot = to_slot[s];
      for (int c = 0; c < 3; ++c) p_.wall_h[3 * slot + c][k] = h[3 * s + c];
      if (h[3 * s] != 0.0 || h[3 * s + 1] != 0.0 || h[3 * s + 2] != 0.0)
        p_.wall_touch[k] |= static_cast<std::uint8_t>(1u << slot);
    }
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
  if (cfg_.dimension == Dimension::Strict2D) flatten_to_plane();
  rebuild();
  // Forces and torques of the last step come from the checkpoint (velocity Verlet needs them),
  // but the per-pair slots are refreshed so snapshots see the contacts.
  const Particles saved = p_;
  refresh_forces();
  p_ = saved;
}

// A quasi-2D state continued in the strict 2D model (the fidelity ladder starts every rung from
// the reference's packing): centres onto the mid-plane z = depth/2, no z motion, spin about z
// only, and the z components of every history and force dropped; the front/back walls' go.
void Engine::flatten_to_plane() {
  kinematics_fresh_ = false;
  const double z_mid = 0.5 * cfg_.depth_m;
  for (std::size_t k = 0; k < p_.size(); ++k) {
    p_.z[k] = z_mid;
    p_.vz[k] = p_.wx[k] = p_.wy[k] = 0.0;
    p_.fz[k] = p_.tx[k] = p_.ty[k] = 0.0;
    for (int slot = 0; slot < p_.wall_slots(); ++slot) p_.wall_h[3 * slot + 2][k] = 0.0;
    for (int slot : {kSlotFront, kSlotBack})
      for (int c = 0; c < 3; ++c) p_.wall_h[3 * slot + c][k] = 0.0;
    p_.wall_touch[k] &= static_cast<std::uint8_t>(~((1u << kSlotFront) | (1u << kSlotBack)));
  }
  for (auto& h : nl_.hz) h = 0.0;
}

// Forces at the current state without advancing the contact histories (as LAMMPS's setup
// force evaluation does).
void Engine::refresh_forces() {
  const std::vector<double> hx = nl_.hx, hy = nl_.hy, hz = nl_.hz;
  const std::vector<std::vector<double>> wh = p_.wall_h;
  const std::vector<std::uint8_t> wall_touch = p_.wall_touch;
  compute_forces();
  kinematics_fresh_ = false;
  nl_.hx = hx;
  nl_.hy = hy;
  nl_.hz = hz;
  p_.wall_h = wh;
  p_.wall_touch = wall_touch;
  nl_.forget_idle_zero();  // the histories put back are not all zero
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

void Engine::set_threads(int n) {
  cfg_.threads = n > 0 ? n : omp_get_num_procs();  // explicit: omp_set_num_threads is sticky
  omp_set_num_threads(cfg_.threads);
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
  // The last half kick of a step is done in the same pass as the next step's first half kick
  // and drift (the same arithmetic as two separate passes, one memory sweep): at the start of
  // that step, or, within this call, at the end of the per-particle pass (not before a state
  // check, which must see the step's end).
  bool first_half_done = false, crossed = false;
  double max_disp2 = 0.0;
  for (int s = 0; s < n; ++s) {
    auto t0 = Clock::now();
    if (!first_half_done) crossed = first_half(&max_disp2, s > 0);
    auto t1 = Clock::now();
    times_.separate_kick_drift_s += std::chrono::duration<double>(t1 - t0).count();
    const double half_skin = 0.5 * cfg_.skin_m;
    if (crossed || max_disp2 > half_skin * half_skin) rebuild();
    auto t2 = Clock::now();
    times_.neighbours_s += std::chrono::duration<double>(t2 - t1).count();
    pair_forces();
    auto t3 = Clock::now();
    times_.pair_kernel_s += std::chrono::duration<double>(t3 - t2).count();
    first_half_done = s < n - 1 && (step_ + 1) % kCheckInterval != 0;
    if (first_half_done)
      crossed = particle_forces_then_first_half(&max_disp2);
    else
      particle_forces();
    auto t4 = Clock::now();
    times_.particle_pass_s += std::chrono::duration<double>(t4 - t3).count();
    if (s == n - 1) second_half();
    ++step_;
    time_ += cfg_.dt_s;
    auto t5 = Clock::now();
    times_.separate_kick_drift_s += std::chrono::duration<double>(t5 - t4).count();
    if (step_ % kCheckInterval == 0) {
      check_state();
      times_.checks_s += seconds_since(t5);
    }
  }
}

void Engine::compute_forces() {
  pair_forces();
  particle_forces();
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
    // Only the outlet lets particles out: one below the exit plane with the plug closed, or beyond the
    // outlet's edges (by more than a diameter, which a grain falling from the outlet cannot drift in
    // the diameter it falls), went through the floor in less than a check interval (a step too
    // large, or gravity or a velocity gone wild); it is not a discharge.
    for (int i = 0; i < n; ++i) {
      if (!(p_.y[i] < geom_.exit_y)) continue;
      const double d = cfg_.diameter_m;
      if (geom_.plug_closed || p_.x[i] < geom_.outlet_left - d || p_.x[i] > geom_.outlet_right + d) {
        std::ostringstream s;
        s << "step " << step_ << " (t = " << time_ << " s): particle " << p_.tag[i] << " left the silo through the floor"
          << (geom_.plug_closed ? " with the plug closed" : " outside the outlet") << ": x = (" << p_.x[i] << ", " << p_.y[i] << ", "
          << p_.z[i] << ") m, v = (" << p_.vx[i] << ", " << p_.vy[i] << ", " << p_.vz[i] << ") m/s";
        throw SimError(s.str());
      }
    }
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
  if (removed || sort_now) {
    p_.gather(order);
    kinematics_fresh_ = false;
  }
  nl_.build(p_, grid_, cutoff_, cfg_.diameter_m, max_tag_);
  find_edge_candidates();
}

}  // namespace silo::sim
