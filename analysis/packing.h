// State measurements from one snapshot: bulk volume fraction, coordination number, overlaps,
// pressure, shear rate and inertial number in the bulk and near the outlet.
//
// Regions (silo coordinates: x across [0, W], y up from the floor y = 0, outlet centred at W/2):
//   bulk:   x ∈ [m d, W − m d],  y ∈ [max(2 D, 5 d), h_fill − s d]  (away from side walls, outlet, surface)
//   outlet: x ∈ [W/2 − D/2, W/2 + D/2],  y ∈ [0, D]                 (the exit region)
// with h_fill the 99.9th percentile of y + r over the particles, m = wall_margin_d, s = surface_margin_d.
// φ = Σ (4/3)π r³ of the particles whose centre is in the region / (region area × depth): centre
// counting, so its error is of order (perimeter · d)/area. Coordination = mean particle-particle
// contacts of those particles; overlaps: mean over the region's particles with contacts of their largest
// δ/R, and the largest δ/R anywhere. Pressure from the contact virial: P = Σ_i virial_i / (dim · V),
// dim = 3 (quasi-2D) or 2 (strict 2D), V = area × depth. Shear rate: mean velocities on a grid of cells
// (cell_d diameters), gradients by differences between neighbouring cells, γ̇ = sqrt(2 D′:D′) with D′ the
// deviatoric in-plane strain rate (simple shear v_x = γ̇ y gives γ̇), averaged over cells.
// Inertial number I = γ̇ d / sqrt(P/ρ). One snapshot's grid velocities carry the grains' fluctuations, so
// in a nearly static bulk γ̇ (and I) is an upper bound set by that noise; average several snapshots.
#pragma once
#include <string>
#include <vector>

#include "analysis/wave_report.h"

namespace silo::sim {
struct Snapshot;
struct SimConfig;
}  // namespace silo::sim

namespace silo::analysis {

// A rectangle in the x–y plane, m.
struct Region {
  double x0_m = 0, x1_m = 0, y0_m = 0, y1_m = 0;
  // True if (x, y) lies inside.
  bool contains(double x, double y) const { return x >= x0_m && x < x1_m && y >= y0_m && y < y1_m; }
  // Area, m².
  double area_m2() const { return (x1_m - x0_m) * (y1_m - y0_m); }
};

// Measurements of one region.
struct RegionStats {
  Region region;
  bool valid = false;                      // false if the region is empty or degenerate
  int n_particles = 0;                     // centres inside
  double phi = kNaN;                       // volume fraction
  double coordination = kNaN;              // mean particle-particle contacts
  double mean_overlap_ratio = kNaN;        // mean over particles with contacts of their max δ/R
  double max_overlap_ratio = kNaN;         // largest δ/R in the region
  double pressure_pa = kNaN;               // contact-virial pressure
  double shear_rate_per_s = kNaN;          // mean γ̇ over grid cells
  double inertial_number = kNaN;           // γ̇ d / sqrt(P/ρ)
};

// Options of measure_packing.
struct PackingOptions {
  double wall_margin_d = 3;                // bulk keeps this many diameters from the side walls
  double surface_margin_d = 5;             // ... and from the free surface
  double cell_d = 4;                       // grid cell size for the velocity gradient, diameters
  int min_particles_per_cell = 3;          // cells with fewer are left out
};

// Everything measure_packing returns.
struct PackingStats {
  double time_s = 0;                       // snapshot time
  double fill_height_m = kNaN;             // 99.9th percentile of y + r
  double max_overlap_ratio = kNaN;         // largest δ/R over all particles
  RegionStats bulk;                        // bulk region
  RegionStats outlet;                      // exit region
  std::vector<std::string> notes;          // e.g. fields the snapshot lacks
};

// Measures a snapshot of a scene (see the file comment for the definitions).
PackingStats measure_packing(const sim::Snapshot& snap, const sim::SimConfig& config, const PackingOptions& options = {});

// Measures one given region (exposed for tests and custom regions).
RegionStats measure_region(const sim::Snapshot& snap, const sim::SimConfig& config, const Region& region,
                           const PackingOptions& options = {});

}  // namespace silo::analysis
