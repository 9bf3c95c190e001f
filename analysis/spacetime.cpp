#include "analysis/spacetime.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "sim/snapshot.h"

namespace silo::analysis {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Fixed-point scales: velocity in units of 2^-32 m/s, volume in units of 2^-40 bin volumes.
constexpr double kVyScale = 4294967296.0;       // 2^32
constexpr double kVolScale = 1099511627776.0;   // 2^40

// ∫ π (R² − u²) du from 0 to u: the volume of a sphere slice between its equator and offset u.
inline double slice_from_equator(double r2, double u) { return M_PI * (r2 * u - u * u * u / 3.0); }
}  // namespace

Column SpacetimeField::column(std::size_t k) const {
  Column c;
  c.time_s = time_s[k];
  const std::size_t nh = n_heights();
  c.vy_m_per_s.assign(vy_m_per_s.begin() + k * nh, vy_m_per_s.begin() + (k + 1) * nh);
  if (phi.size() == vy_m_per_s.size()) c.phi.assign(phi.begin() + k * nh, phi.begin() + (k + 1) * nh);
  return c;
}

void SpacetimeField::append(const Column& c) {
  if (c.vy_m_per_s.size() != n_heights()) throw std::invalid_argument("SpacetimeField::append: wrong column size");
  time_s.push_back(c.time_s);
  vy_m_per_s.insert(vy_m_per_s.end(), c.vy_m_per_s.begin(), c.vy_m_per_s.end());
  if (c.phi.size() == n_heights() && phi.size() == (time_s.size() - 1) * n_heights())
    phi.insert(phi.end(), c.phi.begin(), c.phi.end());
}

SpacetimeField SpacetimeField::from_columns(std::vector<double> height_m, const std::vector<Column>& columns) {
  SpacetimeField f;
  f.height_m = std::move(height_m);
  for (const Column& c : columns) f.append(c);
  return f;
}

SpacetimeField average_in_time(const SpacetimeField& f, std::size_t k) {
  if (k <= 1) return f;
  SpacetimeField out;
  out.height_m = f.height_m;
  const std::size_t nb = f.n_heights(), blocks = f.n_times() / k;
  const bool has_phi = f.phi.size() == f.vy_m_per_s.size();
  out.vy_m_per_s.assign(blocks * nb, 0.0);
  if (has_phi) out.phi.assign(blocks * nb, 0.0);
  std::vector<int> n_vy(nb), n_phi(nb);
  for (std::size_t b = 0; b < blocks; ++b) {
    double t = 0;
    std::fill(n_vy.begin(), n_vy.end(), 0);
    std::fill(n_phi.begin(), n_phi.end(), 0);
    double* vy = &out.vy_m_per_s[b * nb];
    double* phi = has_phi ? &out.phi[b * nb] : nullptr;
    for (std::size_t i = 0; i < k; ++i) {
      const std::size_t row = b * k + i;
      t += f.time_s[row];
      for (std::size_t j = 0; j < nb; ++j) {
        const double v = f.vy_m_per_s[row * nb + j];
        if (std::isfinite(v)) vy[j] += v, ++n_vy[j];
        if (phi) {
          const double p = f.phi[row * nb + j];
          if (std::isfinite(p)) phi[j] += p, ++n_phi[j];
        }
      }
    }
    out.time_s.push_back(t / static_cast<double>(k));
    for (std::size_t j = 0; j < nb; ++j) {
      vy[j] = n_vy[j] ? vy[j] / n_vy[j] : std::numeric_limits<double>::quiet_NaN();
      if (phi) phi[j] = n_phi[j] ? phi[j] / n_phi[j] : std::numeric_limits<double>::quiet_NaN();
    }
  }
  return out;
}

double recommended_sample_interval_s(double speed_m_per_s, double bin_height_m, double dt_s,
                                     double max_bins_per_sample) {
  if (!(speed_m_per_s > 0) || !(bin_height_m > 0) || !(dt_s > 0)) return dt_s;
  // interval = max_bins · bin / c, then floor to a multiple of dt (never below one step).
  const double ideal = max_bins_per_sample * bin_height_m / speed_m_per_s;
  const double steps = std::max(1.0, std::floor(ideal / dt_s * (1.0 + 1e-9)));
  return steps * dt_s;
}

SpacetimeSampler::SpacetimeSampler(double height_m, double bin_height_m, double width_m, double depth_m,
                                   std::size_t window_columns, std::size_t max_pending_columns)
    : bin_height_m_(bin_height_m),
      bin_volume_m3_(width_m * bin_height_m * depth_m),
      window_columns_(std::max<std::size_t>(1, window_columns)),
      max_pending_(std::max<std::size_t>(1, max_pending_columns)) {
  if (!(bin_height_m > 0) || !(height_m > 0) || !(bin_volume_m3_ > 0))
    throw std::invalid_argument("SpacetimeSampler: height, bin height, width and depth must be positive");
  const auto n = static_cast<std::size_t>(std::ceil(height_m / bin_height_m - 1e-9));
  heights_m_.resize(n);
  for (std::size_t j = 0; j < n; ++j) heights_m_[j] = (static_cast<double>(j) + 0.5) * bin_height_m;
  vy_fixed_.assign(n + 2, 0);  // guard bins at both ends
  vol_fixed_.assign(n + 2, 0);
  count_.assign(n + 2, 0);
}

void SpacetimeSampler::set_open_width_fractions(std::vector<double> fraction_per_bin) {
  if (fraction_per_bin.size() != heights_m_.size())
    throw std::invalid_argument("SpacetimeSampler: one open-width fraction per bin");
  open_fraction_ = std::move(fraction_per_bin);
}

void SpacetimeSampler::sample(double time_s, std::span<const double> y_m, std::span<const double> vy_m_per_s,
                              std::span<const double> radius_m) {
  const std::size_t n_particles = std::min({y_m.size(), vy_m_per_s.size(), radius_m.size()});
  const auto nb = static_cast<std::int64_t>(heights_m_.size());
  const double inv_h = 1.0 / bin_height_m_;
  const double vol_to_fixed = kVolScale / bin_volume_m3_;
  std::fill(vy_fixed_.begin(), vy_fixed_.end(), 0);
  std::fill(vol_fixed_.begin(), vol_fixed_.end(), 0);
  std::fill(count_.begin(), count_.end(), 0);

  const double nbd = static_cast<double>(nb);
  // Guard bins: the accumulators have one extra bin below (index 0) and one above (nb + 1); particles
  // outside the silo's bins land there and are discarded, so the hot loop needs no branches.
  // Bin of a height, clamped to the guards: floor(y/h) in [−1, nb], plus one.
  auto bin_of = [&](double yy) {
    const double t = std::clamp(yy * inv_h, -1.0, nbd);
    const auto k = static_cast<std::int64_t>(t);
    return k - (t < static_cast<double>(k) ? 1 : 0) + 1;
  };
  for (std::size_t i = 0; i < n_particles; ++i) {
    const double y = y_m[i], r = radius_m[i];
    // Velocity: the bin holding the centre, vy in fixed point (truncation is per particle, so the
    // integer sum is the same in any order).
    const std::int64_t jc = bin_of(y);
    vy_fixed_[jc] += static_cast<std::int64_t>(vy_m_per_s[i] * kVyScale);
    count_[jc] += 1;
    // Volume: the sphere slice between the planes y_lo and y_hi of each bin it crosses,
    //   V = π [R² u − u³/3] from u_lo = max(y_lo, y−R) − y to u_hi = min(y_hi, y+R) − y.
    const double r2 = r * r;
    const double lo = y - r, hi = y + r;
    const std::int64_t j0 = bin_of(lo);
    if (2.0 * r <= bin_height_m_) {
      // At most two bins (the usual case, bins ≥ 1 d): split at the plane above the lowest one.
      const double plane = static_cast<double>(j0) * bin_height_m_;  // top of guard-indexed bin j0
      const double cut = std::clamp(plane, lo, hi) - y;
      const double below = slice_from_equator(r2, cut) - slice_from_equator(r2, -r);
      const double whole = slice_from_equator(r2, r) - slice_from_equator(r2, -r);
      vol_fixed_[j0] += static_cast<std::int64_t>(below * vol_to_fixed);
      vol_fixed_[std::min<std::int64_t>(j0 + 1, nb + 1)] += static_cast<std::int64_t>((whole - below) * vol_to_fixed);
      continue;
    }
    const std::int64_t j1 = bin_of(hi);
    double v_lo = slice_from_equator(r2, -r);
    for (std::int64_t j = j0; j <= j1; ++j) {
      const double u_hi = std::clamp(static_cast<double>(j) * bin_height_m_, lo, hi) - y;  // top of bin j
      const double v_hi = j == j1 ? slice_from_equator(r2, r) : slice_from_equator(r2, u_hi);
      vol_fixed_[j] += static_cast<std::int64_t>((v_hi - v_lo) * vol_to_fixed);
      v_lo = v_hi;
    }
  }

  Column c;
  c.time_s = time_s;
  c.vy_m_per_s.resize(nb);
  c.phi.resize(nb);
  c.count.assign(count_.begin() + 1, count_.end() - 1);
  for (std::int64_t j = 0; j < nb; ++j) {
    const std::int32_t n = count_[j + 1];
    c.vy_m_per_s[j] = n > 0 ? static_cast<double>(vy_fixed_[j + 1]) / kVyScale / n : kNaN;
    c.phi[j] = static_cast<double>(vol_fixed_[j + 1]) / kVolScale;
    if (!open_fraction_.empty()) c.phi[j] = open_fraction_[j] > 0 ? c.phi[j] / open_fraction_[j] : 0.0;
  }
  ++sampled_;
  if (pending_.size() >= max_pending_) {
    pending_.erase(pending_.begin());
    ++dropped_;
  }
  pending_.push_back(c);
  window_.push_back(std::move(c));
  while (window_.size() > window_columns_) window_.pop_front();
}

void SpacetimeSampler::sample(const sim::Snapshot& snap) { sample(snap.time_s, snap.y, snap.vy, snap.radius); }

std::vector<Column> SpacetimeSampler::take_new_columns() {
  std::vector<Column> out;
  out.swap(pending_);
  return out;
}

SpacetimeField SpacetimeSampler::window_field() const {
  SpacetimeField f;
  f.height_m = heights_m_;
  for (const Column& c : window_) f.append(c);
  return f;
}

}  // namespace silo::analysis
