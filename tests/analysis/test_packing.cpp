// Packing measurements on hand-built snapshots, and the derived scene numbers.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/derived.h"
#include "analysis/json.h"
#include "analysis/packing.h"
#include "sim/config.h"
#include "sim/snapshot.h"

using namespace silo::analysis;
using silo::sim::SimConfig;
using silo::sim::Snapshot;

namespace {
// Particles of diameter 1 on a square lattice of spacing 1 m, centres at (i + 0.5, j + 0.5) for
// i < nx, j < ny, each with 4 contacts, δ/R = 0.01·(1 + i mod 2), virial 2 N m, velocity vx = γ̇ y.
Snapshot lattice(int nx, int ny, double shear_rate) {
  Snapshot s;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      s.tag.push_back(static_cast<int>(s.tag.size()));
      s.x.push_back(i + 0.5);
      s.y.push_back(j + 0.5);
      s.z.push_back(0.55);
      s.vx.push_back(shear_rate * (j + 0.5));
      s.vy.push_back(0.0);
      s.vz.push_back(0.0);
      s.radius.push_back(0.5);
      s.contacts.push_back(4);
      s.overlap_max_ratio.push_back(0.01 * (1 + i % 2));
      s.virial_trace_n_m.push_back(2.0);
    }
  return s;
}
}  // namespace

TEST(Derived, PaperDefaults) {
  // E = 1e5 Pa, ρ = 1, d = 1, G = 1 g = 9.8 m/s²:
  //   Γ = ρ G d / E = 9.8e-5;  c0 = sqrt(1e5) = 316.23 m/s;  v_G = sqrt(2 · 9.8 · 1) = 4.427 m/s;
  //   v_G / c0 = 0.0140;  outlet fall speed sqrt(2 · 9.8 · 15) = 17.15 m/s.
  const SimConfig c;
  const Derived d = derived(c);
  EXPECT_NEAR(d.gamma, 9.8e-5, 1e-12);
  EXPECT_NEAR(d.c0_m_per_s, 316.2278, 1e-3);
  EXPECT_NEAR(d.grain_speed_m_per_s, 4.42719, 1e-5);
  EXPECT_NEAR(d.grain_speed_over_c0, 4.42719 / 316.2278, 1e-7);
  EXPECT_NEAR(d.outlet_fall_speed_m_per_s, std::sqrt(2 * 9.8 * 15), 1e-9);
  EXPECT_NEAR(speed_over_c0(d, 100.0), 100.0 / 316.2278, 1e-6);
}

TEST(Packing, LatticeRegion) {
  // Region x, y ∈ [4, 16): 12 × 12 = 144 centres. φ = 144 · (π/6) / (144 m² · 1.1 m) = (π/6)/1.1 = 0.4760.
  // Coordination 4; mean δ/R = 0.015 (half 0.01, half 0.02), max 0.02.
  // P = Σ virial / (3 V) = 144 · 2 / (3 · 158.4) = 0.6061 Pa.
  // Simple shear v_x = γ̇ y, γ̇ = 0.5 /s: the grid gradient is exact, γ̇ = 0.5; I = γ̇ d / sqrt(P/ρ).
  SimConfig c;
  c.depth_m = 1.1;
  const Snapshot s = lattice(20, 20, 0.5);
  const RegionStats r = measure_region(s, c, {4, 16, 4, 16});
  ASSERT_TRUE(r.valid);
  EXPECT_EQ(r.n_particles, 144);
  EXPECT_NEAR(r.phi, (M_PI / 6.0) / 1.1, 1e-12);
  EXPECT_NEAR(r.coordination, 4.0, 1e-12);
  EXPECT_NEAR(r.mean_overlap_ratio, 0.015, 1e-12);
  EXPECT_NEAR(r.max_overlap_ratio, 0.02, 1e-12);
  const double p = 144 * 2.0 / (3.0 * 144 * 1.1);
  EXPECT_NEAR(r.pressure_pa, p, 1e-12);
  EXPECT_NEAR(r.shear_rate_per_s, 0.5, 1e-9);
  EXPECT_NEAR(r.inertial_number, 0.5 * 1.0 / std::sqrt(p / 1.0), 1e-9);
}

TEST(Packing, RigidRotationHasNoShear) {
  // v = ω × r (vx = −ω y, vy = ω x) is a rigid rotation: the strain rate is zero, so γ̇ = 0.
  SimConfig c;
  Snapshot s = lattice(20, 20, 0.0);
  for (std::size_t i = 0; i < s.x.size(); ++i) s.vx[i] = -0.3 * s.y[i], s.vy[i] = 0.3 * s.x[i];
  const RegionStats r = measure_region(s, c, {2, 18, 2, 18});
  EXPECT_NEAR(r.shear_rate_per_s, 0.0, 1e-9);
}

TEST(Packing, StrictTwoDimensionalPressureUsesTwo) {
  // In the strict 2D model the virial trace has two terms: P = Σ / (2 V).
  SimConfig c;
  c.dimension = silo::sim::Dimension::Strict2D;
  const RegionStats r = measure_region(lattice(10, 10, 0.0), c, {0, 10, 0, 10});
  EXPECT_NEAR(r.pressure_pa, 100 * 2.0 / (2.0 * 100 * c.depth_m), 1e-12);
}

TEST(Packing, SceneRegions) {
  // Silo W = 30, D = 6, d = 1; a 30 × 60 lattice fills to y + r = 60. Bulk: x ∈ [3, 27),
  // y ∈ [max(2D, 5d) = 12, 60 − 5 = 55); outlet: x ∈ [12, 18), y ∈ [0, 6) → 36 particles.
  SimConfig c;
  c.width_m = 30;
  c.outlet_width_m = 6;
  const PackingStats p = measure_packing(lattice(30, 60, 0.0), c);
  EXPECT_NEAR(p.fill_height_m, 60.0, 1e-9);
  EXPECT_NEAR(p.bulk.region.x0_m, 3.0, 1e-12);
  EXPECT_NEAR(p.bulk.region.x1_m, 27.0, 1e-12);
  EXPECT_NEAR(p.bulk.region.y0_m, 12.0, 1e-12);
  EXPECT_NEAR(p.bulk.region.y1_m, 55.0, 1e-12);
  EXPECT_EQ(p.bulk.n_particles, 24 * 43);
  EXPECT_EQ(p.outlet.n_particles, 36);
  EXPECT_NEAR(p.max_overlap_ratio, 0.02, 1e-12);
  EXPECT_TRUE(p.notes.empty());
  const nlohmann::json j = to_json(p);
  EXPECT_NEAR(j["bulk"]["phi"].get<double>(), (M_PI / 6.0) / 1.1, 1e-12);
}

TEST(Packing, MissingContactFieldsAreReportedNotInvented) {
  // A snapshot without contact fields: coordination, overlap and pressure are NaN and one note per
  // missing field says why (W = 20, D = 4 and a 20 × 40 lattice leave a valid bulk y ∈ [8, 35)).
  SimConfig c;
  c.width_m = 20;
  c.outlet_width_m = 4;
  Snapshot s = lattice(20, 40, 0.0);
  s.contacts.clear();
  s.overlap_max_ratio.clear();
  s.virial_trace_n_m.clear();
  const PackingStats p = measure_packing(s, c);
  ASSERT_TRUE(p.bulk.valid);
  EXPECT_NEAR(p.bulk.phi, (M_PI / 6.0) / 1.1, 1e-12);
  EXPECT_TRUE(std::isnan(p.bulk.coordination));
  EXPECT_TRUE(std::isnan(p.bulk.pressure_pa));
  EXPECT_TRUE(std::isnan(p.bulk.inertial_number));
  EXPECT_EQ(p.notes.size(), 3u);
}
