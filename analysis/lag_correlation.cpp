#include "analysis/lag_correlation.h"

#include <algorithm>
#include <cmath>

#include "analysis/peak.h"

namespace silo::analysis {

namespace {
// Sub-sample position of the peak at i: the centroid of r − ½ r_i over the samples around i where r
// exceeds ½ r_i (a broad, noisy bump has many wiggles; its centroid is stable), taken over a window
// symmetric about i (the shorter side's extent) so that the ends of the lag range cannot pull it.
// With no neighbour above half on one side, a parabola through the neighbours.
double refine(const std::vector<double>& r, int i) {
  const int n = static_cast<int>(r.size());
  const double half = 0.5 * r[i];
  int a = i, b = i;
  while (a > 0 && r[a - 1] > half) --a;
  while (b + 1 < n && r[b + 1] > half) ++b;
  const int h = std::min(i - a, b - i);
  if (h == 0) return i + (i > 0 && i + 1 < n ? parabola_offset(r[i - 1], r[i], r[i + 1]) : 0.0);
  double sw = 0, swx = 0;
  for (int k = i - h; k <= i + h; ++k) sw += r[k] - half, swx += (r[k] - half) * k;
  return swx / sw;
}
}  // namespace

LagCorrelation::LagCorrelation(std::size_t n_bins, int groups, int max_lag, int min_separation)
    : max_lag_(std::max(4, max_lag)), n_bins_(n_bins) {
  for (int d = std::max(1, min_separation); d <= 32 && d < static_cast<int>(n_bins); d *= 2) deltas_.push_back(d);
  groups = std::max(1, std::min<int>(groups, static_cast<int>(n_bins)));
  for (int g = 0; g < groups; ++g) {
    group_lo_.push_back(static_cast<int>(n_bins * g / groups));
    group_hi_.push_back(static_cast<int>(n_bins * (g + 1) / groups));
  }
  const std::size_t nl = static_cast<std::size_t>(max_lag_ + 1 + kNeg);
  c_.assign(groups, std::vector<std::vector<double>>(deltas_.size(), std::vector<double>(nl, 0.0)));
  n_ = c_;
}

void LagCorrelation::add(const ColumnRing& ring, const ColumnRing& weight) {
  const std::int64_t k = ring.size() - 1;
  const double* cur = ring.column(k);
  const double* wcur = weight.column(k);
  const int nb = static_cast<int>(n_bins_);
  for (std::size_t g = 0; g < group_lo_.size(); ++g) {
    for (std::size_t d = 0; d < deltas_.size(); ++d) {
      const int delta = deltas_[d];
      const int lo = group_lo_[g], hi = std::min(group_hi_[g], nb - delta);
      if (hi <= lo) continue;
      auto& c = c_[g][d];
      auto& n = n_[g][d];
      // ℓ ≥ 0: the newest column is the later one, z(k − ℓ, j) z(k, j + Δ).
      for (int l = 0; l <= max_lag_ && k - l >= 0; ++l) {
        const double* past = ring.column(k - l);
        const double* wpast = weight.column(k - l);
        double s = 0, np = 0;
        for (int j = lo; j < hi; ++j) s += past[j] * cur[j + delta], np += wpast[j] * wcur[j + delta];
        c[l + kNeg] += s;
        n[l + kNeg] += np;
      }
      // ℓ = −m < 0: the newest column is the earlier one at the upper bin, z(k, j) z(k − m, j + Δ).
      for (int m = 1; m <= kNeg && k - m >= 0; ++m) {
        const double* past = ring.column(k - m);
        const double* wpast = weight.column(k - m);
        double s = 0, np = 0;
        for (int j = lo; j < hi; ++j) s += cur[j] * past[j + delta], np += wcur[j] * wpast[j + delta];
        c[kNeg - m] += s;
        n[kNeg - m] += np;
      }
    }
  }
}

LagCorrelation::Fit LagCorrelation::fit(const std::vector<std::vector<double>>& c,
                                        const std::vector<std::vector<double>>& n) const {
  Fit f;
  const int nl = max_lag_ + 1 + kNeg;
  auto r_at = [&](std::size_t d, int idx) { return n[d][idx] > 0 ? c[d][idx] / n[d][idx] : 0.0; };
  // Smallest separation: earliest local maximum (ℓ ≥ 0) reaching half of the highest correlation.
  std::vector<double> r(nl);
  for (int i = 0; i < nl; ++i) r[i] = r_at(0, i);
  const double rmax = *std::max_element(r.begin() + kNeg, r.end());
  const double nprod = n[0][kNeg];
  if (!(nprod > 0) || !(rmax > 5.0 / std::sqrt(nprod))) return f;
  // The global maximum, unless an earlier peak of at least 0.7 of it is separated from it by a valley
  // below half of it (then that earlier peak: a train's period aliases the lag to ℓ + T, ℓ + 2T, …).
  int first = kNeg;
  for (int i = kNeg; i < nl; ++i)
    if (r[i] > r[first]) first = i;
  for (int i = kNeg; i < first; ++i) {
    if (!(r[i] >= 0.7 * rmax) || r[i] < r[i - 1] || r[i] < r[i + 1]) continue;
    const double valley = *std::min_element(r.begin() + i, r.begin() + first + 1);
    if (valley < 0.5 * rmax) {
      first = i;
      break;
    }
  }
  if (first >= nl - 1) return f;
  std::vector<double> ds, ls;
  ds.push_back(deltas_[0]);
  ls.push_back(refine(r, first) - kNeg);
  // Lag against separation: ℓ = ℓ0 + λ Δ by least squares (a pulse reshaped by the running mean shifts
  // every lag by about the same ℓ0, so the slope is what carries the speed); with one point ℓ0 = 0.
  double lambda = 0, offset = 0, lambda_err = 0;
  auto line = [&]() {
    const double n = static_cast<double>(ds.size());
    if (ds.size() == 1) {
      lambda = ls[0] / ds[0];
      offset = 0;
      lambda_err = 0;
      return;
    }
    double sd = 0, sl = 0, sdd = 0, sdl = 0;
    for (std::size_t i = 0; i < ds.size(); ++i) sd += ds[i], sl += ls[i], sdd += ds[i] * ds[i], sdl += ds[i] * ls[i];
    const double sxx = sdd - sd * sd / n;
    lambda = (sdl - sd * sl / n) / sxx;
    offset = (sl - lambda * sd) / n;
    double ssr = 0;
    for (std::size_t i = 0; i < ds.size(); ++i) ssr += std::pow(ls[i] - offset - lambda * ds[i], 2);
    lambda_err = ds.size() > 2 ? std::sqrt(ssr / (n - 2) / sxx) : 0.0;
  };
  line();
  for (std::size_t d = 1; d < deltas_.size(); ++d) {
    const double pred = offset + lambda * deltas_[d];
    const double win = std::max(1.5, 0.4 * pred);
    if (pred + win > max_lag_ - 1) break;
    for (int i = 0; i < nl; ++i) r[i] = r_at(d, i);
    const int a = std::max(1, static_cast<int>(std::floor(pred - win)) + kNeg);
    const int b = std::min(nl - 2, static_cast<int>(std::ceil(pred + win)) + kNeg);
    int best = -1;
    for (int i = a; i <= b; ++i)
      if (best < 0 || r[i] > r[best]) best = i;
    if (best < 0 || !(r[best] > 5.0 / std::sqrt(std::max(1.0, n[d][best])))) break;
    if (r[best] < r[best - 1] || r[best] < r[best + 1]) break;  // not a local maximum: lost the front
    ds.push_back(deltas_[d]);
    ls.push_back(refine(r, best) - kNeg);
    line();
  }
  if (!(lambda > 0)) return f;
  f.ok = true;
  f.samples_per_bin = lambda;
  // Error: the slope's standard error, floored by a tenth of a lag sample over the largest separation.
  f.err = std::hypot(lambda_err, 0.1 / ds.back());
  return f;
}

Measured LagCorrelation::estimate_bins_per_sample(double u_floor, double u_ceiling) const {
  // Sum over groups for the value.
  auto c_sum = c_[0], n_sum = n_[0];
  for (std::size_t g = 1; g < c_.size(); ++g)
    for (std::size_t d = 0; d < deltas_.size(); ++d)
      for (std::size_t i = 0; i < c_sum[d].size(); ++i) c_sum[d][i] += c_[g][d][i], n_sum[d][i] += n_[g][d][i];
  const Fit total = fit(c_sum, n_sum);
  if (!total.ok) return Measured::unresolved("lag correlation: no significant upward lag between heights");
  const double u = 1.0 / total.samples_per_bin;
  if (u < u_floor) return Measured::unresolved("lag correlation: the lag found is slower than the minimum front speed");
  if (u > u_ceiling) return Measured::unresolved("lag correlation: the lag found is faster than any front can be (c > 1.2 c0)");
  // Scatter of the groups' speeds.
  std::vector<double> us;
  for (std::size_t g = 0; g < c_.size(); ++g) {
    const Fit fg = fit(c_[g], n_[g]);
    if (fg.ok && std::abs(std::log(fg.samples_per_bin / total.samples_per_bin)) < 0.5) us.push_back(1.0 / fg.samples_per_bin);
  }
  const double floor_err = u * total.err / total.samples_per_bin;  // σ_u = u σ_λ / λ
  double err = floor_err;
  if (us.size() >= 2) {
    double mean, sd;
    mean_std(us, mean, sd);
    err = std::hypot(sd / std::sqrt(static_cast<double>(us.size())), floor_err);
  }
  return Measured::of(u, err);
}

}  // namespace silo::analysis
