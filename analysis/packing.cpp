#include "analysis/packing.h"

#include <algorithm>
#include <cmath>

#include "sim/config.h"
#include "sim/snapshot.h"

namespace silo::analysis {

namespace {

// γ̇ over a grid of cells covering the region, from the mean velocities of the particles in each cell.
double shear_rate(const sim::Snapshot& s, const Region& reg, double cell_m, int min_per_cell) {
  const int nx = std::max(1, static_cast<int>(std::floor((reg.x1_m - reg.x0_m) / cell_m)));
  const int ny = std::max(1, static_cast<int>(std::floor((reg.y1_m - reg.y0_m) / cell_m)));
  if (nx < 2 && ny < 2) return kNaN;
  const double hx = (reg.x1_m - reg.x0_m) / nx, hy = (reg.y1_m - reg.y0_m) / ny;
  std::vector<double> sx(nx * ny, 0.0), sy(nx * ny, 0.0);
  std::vector<int> cnt(nx * ny, 0);
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    if (!reg.contains(s.x[i], s.y[i])) continue;
    const int cx = std::min(nx - 1, static_cast<int>((s.x[i] - reg.x0_m) / hx));
    const int cy = std::min(ny - 1, static_cast<int>((s.y[i] - reg.y0_m) / hy));
    sx[cy * nx + cx] += s.vx[i];
    sy[cy * nx + cx] += s.vy[i];
    cnt[cy * nx + cx] += 1;
  }
  auto ok = [&](int cx, int cy) { return cx >= 0 && cx < nx && cy >= 0 && cy < ny && cnt[cy * nx + cx] >= min_per_cell; };
  auto vx = [&](int cx, int cy) { return sx[cy * nx + cx] / cnt[cy * nx + cx]; };
  auto vy = [&](int cx, int cy) { return sy[cy * nx + cx] / cnt[cy * nx + cx]; };
  // Derivative along one axis: central difference where both neighbours exist, else one-sided.
  auto diff = [&](int cx, int cy, int dx, int dy, double h, auto&& v, double& out) {
    const bool p = ok(cx + dx, cy + dy), m = ok(cx - dx, cy - dy);
    if (p && m) out = (v(cx + dx, cy + dy) - v(cx - dx, cy - dy)) / (2 * h);
    else if (p) out = (v(cx + dx, cy + dy) - v(cx, cy)) / h;
    else if (m) out = (v(cx, cy) - v(cx - dx, cy - dy)) / h;
    else return false;
    return true;
  };
  double sum = 0;
  int n = 0;
  for (int cy = 0; cy < ny; ++cy)
    for (int cx = 0; cx < nx; ++cx) {
      if (!ok(cx, cy)) continue;
      double dvx_dx, dvx_dy, dvy_dx, dvy_dy;
      if (!diff(cx, cy, 1, 0, hx, vx, dvx_dx) || !diff(cx, cy, 0, 1, hy, vx, dvx_dy) ||
          !diff(cx, cy, 1, 0, hx, vy, dvy_dx) || !diff(cx, cy, 0, 1, hy, vy, dvy_dy))
        continue;
      // D′xx = (∂x vx − ∂y vy)/2,  Dxy = (∂y vx + ∂x vy)/2,  γ̇ = sqrt(2 D′:D′) = 2 sqrt(D′xx² + Dxy²).
      const double dxx = 0.5 * (dvx_dx - dvy_dy), dxy = 0.5 * (dvx_dy + dvy_dx);
      sum += 2.0 * std::sqrt(dxx * dxx + dxy * dxy);
      ++n;
    }
  return n > 0 ? sum / n : kNaN;
}

}  // namespace

RegionStats measure_region(const sim::Snapshot& s, const sim::SimConfig& c, const Region& reg, const PackingOptions& opt) {
  RegionStats r;
  r.region = reg;
  if (!(reg.area_m2() > 0)) return r;
  const std::size_t n = s.y.size();
  const bool has_contacts = s.contacts.size() == n, has_overlap = s.overlap_max_ratio.size() == n,
             has_virial = s.virial_trace_n_m.size() == n;
  double vol = 0, virial = 0, overlap_sum = 0, overlap_max = 0;
  long contacts = 0;
  int with_contacts = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!reg.contains(s.x[i], s.y[i])) continue;
    ++r.n_particles;
    const double rad = s.radius[i];
    vol += 4.0 / 3.0 * M_PI * rad * rad * rad;
    if (has_contacts) contacts += s.contacts[i];
    if (has_virial) virial += s.virial_trace_n_m[i];
    if (has_overlap) {
      overlap_max = std::max(overlap_max, s.overlap_max_ratio[i]);
      if (!has_contacts || s.contacts[i] > 0) overlap_sum += s.overlap_max_ratio[i], ++with_contacts;
    }
  }
  if (r.n_particles == 0) return r;
  const double volume = reg.area_m2() * c.depth_m;
  r.valid = true;
  r.phi = vol / volume;
  if (has_contacts) r.coordination = static_cast<double>(contacts) / r.n_particles;
  if (has_overlap) {
    r.max_overlap_ratio = overlap_max;
    if (with_contacts > 0) r.mean_overlap_ratio = overlap_sum / with_contacts;
  }
  const double dim = c.dimension == sim::Dimension::Strict2D ? 2.0 : 3.0;
  if (has_virial) r.pressure_pa = std::abs(virial) / (dim * volume);
  if (s.vx.size() == n && s.vy.size() == n)
    r.shear_rate_per_s = shear_rate(s, reg, opt.cell_d * c.diameter_m, opt.min_particles_per_cell);
  // I = γ̇ d / sqrt(P/ρ).
  if (r.pressure_pa > 0 && std::isfinite(r.shear_rate_per_s))
    r.inertial_number = r.shear_rate_per_s * c.diameter_m / std::sqrt(r.pressure_pa / c.density_kg_per_m3);
  return r;
}

PackingStats measure_packing(const sim::Snapshot& s, const sim::SimConfig& c, const PackingOptions& opt) {
  PackingStats p;
  p.time_s = s.time_s;
  const std::size_t n = s.y.size();
  if (s.contacts.size() != n) p.notes.push_back("snapshot has no contact counts: coordination unknown");
  if (s.overlap_max_ratio.size() != n) p.notes.push_back("snapshot has no overlaps: δ/R unknown");
  if (s.virial_trace_n_m.size() != n) p.notes.push_back("snapshot has no virial: pressure and inertial number unknown");
  if (n == 0) {
    p.notes.push_back("no particles");
    return p;
  }
  std::vector<double> top(n);
  for (std::size_t i = 0; i < n; ++i) top[i] = s.y[i] + s.radius[i];
  const std::size_t q = std::min(n - 1, static_cast<std::size_t>(std::floor(0.999 * static_cast<double>(n - 1))));
  std::nth_element(top.begin(), top.begin() + q, top.end());
  p.fill_height_m = top[q];
  if (s.overlap_max_ratio.size() == n)
    p.max_overlap_ratio = *std::max_element(s.overlap_max_ratio.begin(), s.overlap_max_ratio.end());
  const double d = c.diameter_m, w = c.width_m, dd = c.outlet_width_m;
  const Region bulk{opt.wall_margin_d * d, w - opt.wall_margin_d * d, std::max(2.0 * dd, 5.0 * d),
                    p.fill_height_m - opt.surface_margin_d * d};
  if (bulk.x1_m > bulk.x0_m && bulk.y1_m > bulk.y0_m) {
    p.bulk = measure_region(s, c, bulk, opt);
  } else {
    p.bulk.region = bulk;
    p.notes.push_back("no bulk region: the packing is lower than 2 D + the surface margin");
  }
  const Region outlet{0.5 * (w - dd), 0.5 * (w + dd), 0.0, dd};
  p.outlet = measure_region(s, c, outlet, opt);
  return p;
}

}  // namespace silo::analysis
