#include "analysis/slant_stack.h"

#include <algorithm>
#include <cmath>

#include "analysis/peak.h"

namespace silo::analysis {

namespace {
constexpr std::size_t kMaxTimeBlocks = 64;
}  // namespace

SlantStack::SlantStack(std::size_t n_bins, int block_bins, double u_min, double u_max, double ratio) {
  block_ = std::max(2, std::min<int>(block_bins, static_cast<int>(n_bins)));
  for (double u = u_min; u <= u_max * (1 + 1e-12); u *= ratio) u_.push_back(u);
  for (double u : u_) {
    const int len = static_cast<int>(std::ceil((block_ - 1) / u - 1e-9));
    len_.push_back(len);
    max_len_ = std::max<std::size_t>(max_len_, len);
  }
  // Non-overlapping blocks from the bottom; a remainder of at least half a block gets a block aligned to the top.
  for (int j0 = 0; j0 + block_ <= static_cast<int>(n_bins); j0 += block_) block_j0_.push_back(j0);
  const int rest = static_cast<int>(n_bins) - (block_j0_.empty() ? 0 : block_j0_.back() + block_);
  if (rest >= block_ / 2 && static_cast<int>(n_bins) >= block_) block_j0_.push_back(static_cast<int>(n_bins) - block_);
  sum_.assign(block_j0_.size(), std::vector<double>(u_.size(), 0.0));
  s_.assign(block_j0_.size(), 0.0);
  var_.assign(block_j0_.size(), 0.0);
  count_.assign(u_.size(), 0);
}

void SlantStack::add(const ColumnRing& ring, const ColumnRing& weight) {
  const std::int64_t newest = ring.size() - 1;
  for (std::size_t i = 0; i < u_.size(); ++i) {
    const std::int64_t k0 = newest - len_[i];
    if (k0 < 0) continue;
    // Line points m = 0 … B−1: column k0 + m/u = k0 + kf_m + w_m; the same offsets serve every block,
    // so the two column pointers are fetched once per m and the blocks run in the inner loop.
    const double inv_u = 1.0 / u_[i];
    const std::size_t nblk = block_j0_.size();
    std::fill(s_.begin(), s_.end(), 0.0);
    std::fill(var_.begin(), var_.end(), 0.0);
    for (int m = 0; m < block_; ++m) {
      const double x = m * inv_u;
      const auto kf = static_cast<std::int64_t>(x);
      const double w = x - static_cast<double>(kf);
      const std::int64_t k = k0 + kf;
      const bool two = w > 0 && k + 1 <= newest;
      const double* lo = ring.column(k);
      const double* hi = two ? ring.column(k + 1) : lo;
      const double* wlo = weight.column(k);
      const double* whi = two ? weight.column(k + 1) : wlo;
      // Noise expectation of point m: (1−w)² ω_lo + w² ω_hi, with ω = 1 for an analysed bin, 0 for a
      // masked one (whose z is 0 in the ring).
      const double a2 = (1 - w) * (1 - w), b2 = w * w;
      for (std::size_t b = 0; b < nblk; ++b) {
        const int j = block_j0_[b] + m;
        s_[b] += (1 - w) * lo[j] + w * hi[j];
        var_[b] += a2 * wlo[j] + b2 * whi[j];
      }
    }
    double line_sum = 0;
    for (std::size_t b = 0; b < nblk; ++b) {
      sum_[b][i] += s_[b] * s_[b] - var_[b];
      line_sum += s_[b] * s_[b] - var_[b];
    }
    ++count_[i];
    // Time block of this start column (merge neighbours pairwise beyond kMaxTimeBlocks).
    std::size_t tb = static_cast<std::size_t>(k0 / tblock_len_);
    while (tb >= kMaxTimeBlocks) {
      std::vector<std::vector<double>> s2((tsum_.size() + 1) / 2, std::vector<double>(u_.size(), 0.0));
      std::vector<std::vector<std::int64_t>> c2(s2.size(), std::vector<std::int64_t>(u_.size(), 0));
      for (std::size_t t = 0; t < tsum_.size(); ++t)
        for (std::size_t q = 0; q < u_.size(); ++q) s2[t / 2][q] += tsum_[t][q], c2[t / 2][q] += tcount_[t][q];
      tsum_.swap(s2);
      tcount_.swap(c2);
      tblock_len_ *= 2;
      tb = static_cast<std::size_t>(k0 / tblock_len_);
    }
    if (tb >= tsum_.size()) {
      tsum_.resize(tb + 1, std::vector<double>(u_.size(), 0.0));
      tcount_.resize(tb + 1, std::vector<std::int64_t>(u_.size(), 0));
    }
    tsum_[tb][i] += line_sum;
    ++tcount_[tb][i];
  }
}

std::vector<double> SlantStack::excess() const {
  std::vector<double> m(u_.size(), 0.0);
  for (std::size_t i = 0; i < u_.size(); ++i) {
    if (count_[i] == 0) continue;
    for (const auto& row : sum_) m[i] += row[i];
    m[i] /= static_cast<double>(count_[i]);
  }
  return m;
}

SlantStack::Peak SlantStack::find_peak(const std::vector<double>& m, std::size_t first) const {
  Peak p;
  const std::size_t n = m.size();
  if (first + 3 > n) return p;
  std::size_t best = first;
  for (std::size_t i = first + 1; i < n; ++i)
    if (m[i] > m[best]) best = i;
  p.height = m[best];
  const std::vector<double> range(m.begin() + first, m.end());
  const double med = median_of(range);
  p.spread = mad_sigma(range);
  // Significant: an interior maximum with positive excess, at least twice the curve's median (lines
  // crossing a front at any slope pick up some of its energy, so the background is not zero).
  if (best == first || best + 1 == n || !(m[best] > 0) || !(m[best] > 2.0 * std::max(0.0, med))) return p;
  const double log_ratio = std::log(u_[1] / u_[0]);
  const double delta = parabola_offset(m[best - 1], m[best], m[best + 1]);
  p.u = u_[best] * std::exp(delta * log_ratio);
  // Half width at half maximum (above the median), in log u, interpolated on each side.
  const double half = med + 0.5 * (m[best] - med);
  double left = 0, right = 0;
  std::size_t i = best;
  while (i > first && m[i - 1] > half) --i;
  left = (i > first) ? (best - i) + (m[i] - half) / (m[i] - m[i - 1]) : static_cast<double>(best - first);
  i = best;
  while (i + 1 < n && m[i + 1] > half) ++i;
  right = (i + 1 < n) ? (i - best) + (m[i] - half) / (m[i] - m[i + 1]) : static_cast<double>(n - 1 - best);
  p.hwhm_log = 0.5 * (left + right) * log_ratio;
  p.ok = true;
  return p;
}

Measured SlantStack::estimate_bins_per_sample(double u_floor, double u_ceiling) const {
  // Trial speeds searched: u_floor ≤ u ≤ u_ceiling (the curves are cut at the ceiling, so a peak at
  // or beyond it is not an interior peak).
  std::size_t end = u_.size();
  while (end > 0 && u_[end - 1] > u_ceiling) --end;
  std::vector<double> m = excess();
  m.resize(end);
  std::size_t first = 0;
  while (first < end && u_[first] < u_floor) ++first;
  const Peak total = find_peak(m, first);
  if (!total.ok) return Measured::unresolved("slant stack: no significant interior peak in the searched speed range");
  // Per-block peaks near the global one (within 3 half-widths), for height blocks and for time blocks.
  auto near_peak = [&](std::vector<double> mb, std::vector<double>& out) {
    mb.resize(end);
    const Peak pb = find_peak(mb, first);
    if (pb.ok && std::abs(std::log(pb.u / total.u)) < 3 * std::max(total.hwhm_log, 1e-3)) out.push_back(pb.u);
  };
  std::vector<double> us_height, us_time;
  for (std::size_t b = 0; b < sum_.size(); ++b) {
    std::vector<double> mb(u_.size(), 0.0);
    for (std::size_t i = 0; i < u_.size(); ++i) mb[i] = count_[i] ? sum_[b][i] / count_[i] : 0.0;
    near_peak(mb, us_height);
  }
  for (std::size_t t = 0; t < tsum_.size(); ++t) {
    // Speeds without lines in this block (slow lines still in flight) count as zero excess, as in the total.
    std::vector<double> mt(u_.size(), 0.0);
    for (std::size_t i = 0; i < u_.size(); ++i) mt[i] = tcount_[t][i] ? tsum_[t][i] / tcount_[t][i] : 0.0;
    near_peak(mt, us_time);
  }
  const std::vector<double>& us = us_time.size() > us_height.size() ? us_time : us_height;
  const double grid_floor = total.u * (u_[1] / u_[0] - 1.0) / 4.0;  // a quarter grid step
  double err;
  if (us.size() >= 3) {
    double mean, sd;
    mean_std(us, mean, sd);
    err = std::hypot(sd / std::sqrt(static_cast<double>(us.size())), grid_floor);
  } else {
    err = std::hypot(0.5 * total.u * total.hwhm_log, grid_floor);
  }
  return Measured::of(total.u, err);
}

}  // namespace silo::analysis
