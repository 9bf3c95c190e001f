// Engine: the DEM silo of docs/PHYSICS.md. One step is velocity Verlet as LAMMPS
// `fix nve/sphere`:
//   1. half kick  v += dt/2 F/m,  w += dt/2 T/I;  drift  x += dt v
//   2. neighbours: rebuild the list when a particle moved more than skin/2, or one left the silo
//   3. contacts:   pair forces (Hertz-Mindlin, contact_model.h), gathered per particle in tag order
//   4. walls:      side, front/back, bottom with outlet corners, plug; gravity
//   5. half kick  v += dt/2 F/m,  w += dt/2 T/I
// Each phase is timed into `PhaseTimes`. The protocol (settle with the plug in, open, drain) is
// driven from outside through settle()/open_outlet()/step(); see protocol.h.
// The scenes are monodisperse (one radius, one mass), which the contact constants use.
#pragma once
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/checkpoint.h"
#include "sim/config.h"
#include "sim/contact_model.h"
#include "sim/exit_record.h"
#include "sim/kinematics.h"
#include "sim/neighbor_list.h"
#include "sim/particles.h"
#include "sim/silo_geometry.h"
#include "sim/snapshot.h"
#include "sim/walls/wall_list.h"

namespace silo::sim {

// A run that cannot go on: NaN, a particle through a wall, an overlap beyond the model's range.
class SimError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Wall-clock seconds spent in each part of the step since the last reset (docs/engine.md).
struct PhaseTimes {
  double neighbours_s = 0;        // the skin check and the neighbour-list rebuilds
  double pair_kernel_s = 0;       // pair_forces: every listed pair into its own result slot
  double particle_pass_s = 0;     // the per-particle pass: pair sums, walls, gravity, drag and, within a
                                  // step() call, the next step's fused half kick and drift
  double separate_kick_drift_s = 0;  // the kicks and drifts not fused into that pass: a call's first
                                  // step, the steps before a check, the last half kick
  double checks_s = 0;            // the state checks every kCheckInterval steps
  double total() const { return neighbours_s + pair_kernel_s + particle_pass_s + separate_kick_drift_s + checks_s; }
};

class Engine {
 public:
  // Creates the particles with the protocol's init method (plug closed).
  explicit Engine(const SimConfig& cfg);
  // Continues from a checkpoint (same config; a quasi-2D checkpoint given a strict 2D config is
  // flattened onto the mid-plane, see flatten_to_plane).
  Engine(const SimConfig& cfg, const Checkpoint& cp);

  void step(int n = 1);                 // advance n steps
  void open_outlet();                   // remove the plug at once
  void set_settle_damping(double per_s) { settle_damping_ = per_s; }  // temporary drag (0 = off)
  void set_gravity_g(double g);         // live change (GUI)
  // Threads for the next steps (0 = all cores). Every bit of the result is the same for any count,
  // so a run may change it between steps (app/run/thread_tuner.h does).
  void set_threads(int n);
  void set_youngs_modulus(double E);    // live change (GUI)
  void reset_clock();                   // time and step back to zero (at the opening)
  void refresh_forces();                // recompute forces at the current state, histories untouched

  double time_s() const { return time_; }
  std::int64_t step_count() const { return step_; }
  bool outlet_open() const { return !geom_.plug_closed; }
  std::size_t particle_count() const { return p_.size(); }
  const Particles& particles() const { return p_; }
  const SimConfig& config() const { return cfg_; }
  const SiloGeometry& geometry() const { return geom_; }
  const WallList& walls() const { return walls_; }
  const NeighborList& neighbours() const { return nl_; }
  const std::vector<ExitRecord>& exits() const { return exits_; }

  double kinetic_energy_j() const;      // translational + rotational, summed in tag order
  double max_overlap_ratio() const;     // max delta/R over pair and wall contacts at the last evaluation
  double wall_overlap_ratio(std::size_t i) const;  // delta/R of particle i at its nearest wall
  double max_overlap_seen() const { return max_overlap_seen_; }
  std::uint64_t state_hash() const;     // hash of the tag-ordered state (positions, velocities, spins, histories)
  Snapshot snapshot() const;            // copy in tag order, with contact counts, overlaps, virials
  Checkpoint checkpoint() const;

  PhaseTimes& phase_times() { return times_; }
  void set_sort_every(int rebuilds) { sort_every_ = rebuilds; }
  // Below this many particles the loops run on one thread (the fork/join would cost more).
  void set_parallel_threshold(int n) { parallel_threshold_ = n; nl_.parallel_threshold = n; }
  void set_idle_blocks(bool on) { nl_.idle_blocks = on; }  // tests: the pair kernel's shortcut off
  std::function<void(const std::string&)> on_warning;  // warnings (overlap beyond Hertz validity, ...)

  // Stability limit of the time step for this scene: 0.2 of the Rayleigh time
  // t_R = pi R sqrt(rho/G_s) / (0.1631 nu + 0.8766), G_s = E / (2 (1 + nu)).
  static double rayleigh_time_s(const SimConfig& cfg);
  static double max_stable_dt_s(const SimConfig& cfg);

  static constexpr int kCheckInterval = 50;       // steps between NaN / escape / overlap checks
  static constexpr double kHertzValidity = 0.1;   // delta/R beyond which Hertz is outside its validity (warning)
  // delta/R at which the run stops: a pair's centres within 0.1 R (a twentieth of a diameter), or a
  // centre 0.9 R behind a wall's surface: the spheres are passing through each other or the wall.
  // Hertz itself is defined up to delta = 2R (LAMMPS's pair force runs on to there), and silo's walls
  // push a centre behind their surface back out. Beyond 1 (the old limit) run only the paper's
  // high-G, low-E corners: on the paper scene at E = 1e4, G = 10 g settles to 1.17 and drains at up
  // to 1.17, G = 20 g settles to 1.41 and drains at up to 1.55 (bulk phi 3.6: the spheres
  // interpenetrate; docs/sweep.md, "The high-G, low-E corners").
  static constexpr double kOverlapLimit = 1.9;

 private:
  SimConfig cfg_;
  SiloGeometry geom_;
  WallList walls_{cfg_};  // every wall but front and back, and the history slots (sim/walls/wall_list.h)
  ContactMaterial mat_;
  ContactConstants pair_k_, wall_k_;   // contact constants of two equal spheres, and of a sphere at a wall
  Particles p_;
  NeighborList nl_;
  CellGrid grid_;
  double cutoff_ = 0;
  double time_ = 0;
  std::int64_t step_ = 0;
  std::int32_t max_tag_ = 0;
  double gravity_ = 0;           // m/s^2 along -y
  double settle_damping_ = 0;    // 1/s
  int sort_every_ = 20;
  int parallel_threshold_ = 2048;
  double max_overlap_seen_ = 0;
  bool warned_overlap_ = false;
  std::vector<ExitRecord> exits_;
  PhaseTimes times_;
  std::uint64_t rng_state_ = 0;

  std::vector<Kinematics> kinematics_;  // particle-major (x, v, w) for the pair kernel (kinematics.h)
  bool kinematics_fresh_ = false;       // false after any change to x, v or w not written there
  void write_kinematics();
  void write_kinematics_range(int begin, int end);

  void setup_geometry();
  void flatten_to_plane();
  void rebuild();
  void compute_forces();
  void pair_forces();            // pair_forces.cpp
  template <class T, bool Planar>
  void pair_forces_t();
  static constexpr int kParticleBlock = 256;  // the per-particle passes work in blocks of this size
  void particle_forces();        // wall_forces.cpp: per particle, in blocks [begin, end):
  void gather_pair_forces(int begin, int end);  //   gravity + the pair slots (pair_forces.cpp)
  template <class T>
  void depth_wall_forces(int begin, int end);   //   front and back walls
  void edge_wall_forces(int begin, int end);    //   the wall list: sides, floor with its outlet corners and plug, hopper
  std::vector<std::int32_t> edge_candidates_;   //   (for the particles found at the last build)
  void find_edge_candidates();
  void settling_drag(int begin, int end);       //   the temporary drag
  bool first_half(double* max_disp2, bool finish_previous);  // integrate.cpp
  template <bool Planar, bool Twice>
  bool kick_drift(double* max_disp2);  // true if a particle crossed the exit plane
  template <bool Planar, bool Twice>
  void kick_drift_range(int begin, int end, double& max_disp2, int& crossed);
  // particle_forces, then in the same pass the next step's first half (the half kick that ends
  // this step folded in); returns first_half's result.
  bool particle_forces_then_first_half(double* max_disp2);
  template <bool ThenFirstHalf>
  void particle_pass(double* max_disp2, int* crossed);
  void second_half();
  void check_state();
};

}  // namespace silo::sim
