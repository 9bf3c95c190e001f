#include "analysis/wave_beam.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <sstream>
#include <unsupported/Eigen/FFT>

#include "analysis/peak.h"

namespace silo::analysis {

namespace {

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

// The value at quantile q of the finite entries (linear between order statistics).
double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  if (v.empty()) return kNaN;
  const double x = q * static_cast<double>(v.size() - 1);
  const auto i = static_cast<std::size_t>(x);
  return i + 1 < v.size() ? v[i] + (x - i) * (v[i + 1] - v[i]) : v[i];
}

// Minima of b deeper than `prominence` below the maxima on both sides (a peak detector with
// hysteresis: after a minimum the signal must rise by `prominence` before the next one counts).
std::vector<std::size_t> deep_minima(const std::vector<double>& b, double prominence) {
  std::vector<std::size_t> out;
  if (b.empty()) return out;
  double mx = b[0], mn = b[0];
  std::size_t imn = 0;
  bool seeking_min = false;  // first wait for a fall of `prominence` from a maximum
  for (std::size_t i = 1; i < b.size(); ++i) {
    const double v = b[i];
    if (seeking_min) {
      if (v < mn) mn = v, imn = i;
      if (v > mn + prominence) {
        out.push_back(imn);
        seeking_min = false;
        mx = v;
      }
    } else {
      if (v > mx) mx = v;
      if (v < mx - prominence) {
        seeking_min = true;
        mn = v, imn = i;
      }
    }
  }
  return out;
}

// Bartlett's factor B = 1 + 2 Σ_{k≥1} ρ(k)² of white noise through the filter with impulse response h:
// ρ is the autocorrelation of h.
double bartlett_factor(const std::vector<double>& h) {
  double r0 = 0, b = 1;
  for (double x : h) r0 += x * x;
  for (std::size_t k = 1; k < h.size(); ++k) {
    double r = 0;
    for (std::size_t i = 0; i + k < h.size(); ++i) r += h[i] * h[i + k];
    b += 2 * (r / r0) * (r / r0);
  }
  return b;
}

// The derivative of a Gaussian of σ = `sigma` samples, truncated at ±4σ: h_i = −i e^{−i²/2σ²}, i = −R … R.
std::vector<double> gaussian_derivative(double sigma) {
  const auto reach = static_cast<long>(std::ceil(4 * sigma));
  std::vector<double> h;
  for (long i = -reach; i <= reach; ++i)
    h.push_back(-static_cast<double>(i) * std::exp(-0.5 * static_cast<double>(i * i) / (sigma * sigma)));
  return h;
}

// Lag (in samples, refined by a parabola) of the highest point of an autocorrelation's first hump above
// 0.15 after its first negative value, if it stands out of the noise; NaN otherwise (NaN entries end
// the search; a later maximum would be a multiple of the period). Against the null of speckle (white
// noise through the same smoothing and difference), R(τ) from N(τ) pairs has the standard error
// σ_R = sqrt(B / N(τ)) (Bartlett, B from bartlett_factor); the repeat must reach 2.5 σ_R. Speckle alone
// still passes that at some heights (the search over many lags), which is why the heights must also
// repeat together (measure()); the silo fields' repeats are 0.2–0.6 at 2.5–10 σ_R. The search starts
// at `min_lag`: a band's own correlation (its width) must have ended first.
double first_acf_peak(const std::vector<double>& acf, const std::vector<double>& pairs, double bartlett,
                      std::size_t min_lag) {
  std::size_t i = std::max<std::size_t>(1, min_lag);
  while (i < acf.size() && std::isfinite(acf[i]) && acf[i] >= 0) ++i;
  for (++i; i + 1 < acf.size(); ++i) {
    if (!std::isfinite(acf[i + 1]) || !std::isfinite(acf[i - 1])) return kNaN;
    if (acf[i] >= 0.15) {
      // The first hump that reaches 0.15 holds the repeat, or there is none (a later one would be a
      // multiple of the period): its highest point, so that a wiggle on its rising flank is not taken.
      std::size_t top = i;
      for (std::size_t k = i; k + 1 < acf.size() && std::isfinite(acf[k + 1]) && acf[k] >= 0.15; ++k)
        if (acf[k] > acf[top]) top = k;
      if (top + 1 >= acf.size() || !std::isfinite(acf[top + 1])) return kNaN;
      if (acf[top] < 2.5 * std::sqrt(bartlett / std::max(1.0, pairs[top]))) return kNaN;
      return static_cast<double>(top) + parabola_offset(acf[top - 1], acf[top], acf[top + 1]);
    }
  }
  return kNaN;
}

// One height's autocorrelation sums for lags 0 … n/2 − 1: of the beam's smoothed rate of change d
// (Σ d_k d_{k+τ}) and of its detrended level s (Σ s_k s_{k+τ}), each in units of its variance, and
// the number of defined pairs N(τ).
struct HeightAcf {
  std::vector<double> products, level_products, pairs;
};

// The lag (samples) of the first repeat of the heights' pooled autocorrelation, leaving out height
// `skip` (skip ≥ size: none):
//
//   R(τ) = Σ_r P_r(τ) / Σ_r N_r(τ),   P_r = Σ_k d_k d_{k+τ} / var_r,
//
// defined where the pairs are at least half those at zero lag. Each height weighs as its defined
// pairs; under the null of speckle the heights are independent (their beams share no bin), so R has
// the standard error sqrt(B / Σ N_r(τ)) and first_acf_peak applies to the pool. Pooling gains what
// the short record lacks: at E = 1e4 a 10 s drain holds three or four periods, and one height alone
// often has too few pairs at the period's lag to stand out.
double pooled_repeat(const std::vector<HeightAcf>& acfs, std::size_t skip, double bartlett) {
  const std::size_t n = acfs.front().products.size();
  std::vector<double> num(n, 0.0), level(n, 0.0), den(n, 0.0);
  for (std::size_t r = 0; r < acfs.size(); ++r) {
    if (r == skip) continue;
    for (std::size_t lag = 0; lag < n; ++lag)
      num[lag] += acfs[r].products[lag], level[lag] += acfs[r].level_products[lag], den[lag] += acfs[r].pairs[lag];
  }
  if (!(den[0] > 0)) return kNaN;
  // The rate of change of a band train has its first negative lobe at the speckle's own scale (the
  // smoothing), and may turn positive again while one band still correlates with itself: at E = 1e4
  // the bands last ~0.5 s, and (with the first filter) a hump at 0.12 s was taken for the repeat. So the search starts where the pooled level's correlation first goes negative: past a
  // band's own width.
  std::vector<double> acf(n, kNaN);
  std::size_t min_lag = n;
  for (std::size_t lag = 0; lag < n; ++lag)
    if (den[lag] >= 0.5 * den[0]) {
      acf[lag] = num[lag] / den[lag];
      if (min_lag == n && level[lag] < 0) min_lag = lag;
    }
  return first_acf_peak(acf, den, bartlett, min_lag);
}

}  // namespace

BeamHistory::BeamHistory(std::size_t n_bins, BeamParams params)
    : n_bins_(n_bins), p_(params), acc_vy_(n_bins, 0.0), acc_w_(n_bins, 0.0) {}

void BeamHistory::add(const std::vector<double>& vy, const std::vector<double>& weight) {
  // Average `stride_` original columns into one stored column: vy = Σ ω vy / Σ ω, ω = 1 where at least
  // half of them were in the flowing region.
  for (std::size_t j = 0; j < n_bins_; ++j) {
    const double w = (j < weight.size() && j < vy.size() && std::isfinite(vy[j])) ? weight[j] : 0.0;
    acc_w_[j] += w;
    acc_vy_[j] += w > 0 ? w * vy[j] : 0.0;
  }
  if (++acc_n_ < stride_) return;
  if ((columns_ + 1) * n_bins_ > p_.max_values) decimate();
  if (acc_n_ < stride_) return;  // decimate() left a partial column in the accumulator
  for (std::size_t j = 0; j < n_bins_; ++j) {
    const bool in = acc_w_[j] >= 0.5 * stride_ && acc_w_[j] > 0;
    vy_.push_back(in ? static_cast<float>(acc_vy_[j] / acc_w_[j]) : 0.0f);
    w_.push_back(in ? 1 : 0);
  }
  ++columns_;
  std::fill(acc_vy_.begin(), acc_vy_.end(), 0.0);
  std::fill(acc_w_.begin(), acc_w_.end(), 0.0);
  acc_n_ = 0;
}

void BeamHistory::decimate() {
  // Pairs of stored columns become one; an odd last column and the pending one go back into the
  // accumulator (as `stride_` and `acc_n_` original samples of the doubled stride).
  const std::size_t pairs = columns_ / 2;
  for (std::size_t i = 0; i < pairs; ++i)
    for (std::size_t j = 0; j < n_bins_; ++j) {
      const std::size_t a = 2 * i * n_bins_ + j, b = a + n_bins_;
      const int n = w_[a] + w_[b];
      vy_[i * n_bins_ + j] = n > 0 ? (w_[a] * vy_[a] + w_[b] * vy_[b]) / static_cast<float>(n) : 0.0f;
      w_[i * n_bins_ + j] = n > 0 ? 1 : 0;
    }
  if (columns_ % 2 == 1) {
    const std::size_t last = (columns_ - 1) * n_bins_;
    for (std::size_t j = 0; j < n_bins_; ++j) {
      acc_w_[j] += w_[last + j] * stride_;
      acc_vy_[j] += w_[last + j] * stride_ * static_cast<double>(vy_[last + j]);
    }
    acc_n_ += stride_;
  }
  columns_ = pairs;
  vy_.resize(columns_ * n_bins_);
  w_.resize(columns_ * n_bins_);
  stride_ *= 2;
}

std::vector<double> BeamHistory::beam(std::size_t jr, double shift, int H) const {
  // b(k) = Σ_j ω vy (k + (j − jr) shift, j) / Σ_j ω (…), linear interpolation in the column index.
  const std::size_t n = columns_;
  std::vector<double> num(n, 0.0), den(n, 0.0), out(n, kNaN);
  const std::size_t j0 = jr >= static_cast<std::size_t>(H) ? jr - H : 0, j1 = std::min(n_bins_ - 1, jr + H);
  for (std::size_t j = j0; j <= j1; ++j) {
    const double x = (static_cast<double>(j) - static_cast<double>(jr)) * shift;
    const double kf = std::floor(x);
    const double fr = x - kf;
    const auto off = static_cast<long long>(kf);
    for (std::size_t k = 0; k < n; ++k) {
      const long long kk = static_cast<long long>(k) + off;
      if (kk < 0 || kk + 1 >= static_cast<long long>(n)) continue;
      const std::size_t a = static_cast<std::size_t>(kk) * n_bins_ + j, b = a + n_bins_;
      num[k] += (1 - fr) * w_[a] * vy_[a] + fr * w_[b] * vy_[b];
      den[k] += (1 - fr) * w_[a] + fr * w_[b];
    }
  }
  const double need = 0.5 * static_cast<double>(2 * H + 1);
  for (std::size_t k = 0; k < n; ++k)
    if (den[k] >= need) out[k] = num[k] / den[k];
  return out;
}

BeamFrequency BeamHistory::measure(double u, double dt_s) const {
  BeamFrequency r;
  const double dt = dt_s * stride_;  // interval of the stored columns
  const std::size_t n = columns_;
  r.record_s = static_cast<double>(n) * dt;
  // The half width: half_width_bins, or a tenth of the flowing column where that is shorter (at least
  // 8 bins), so that a short column still gives several independent heights.
  std::size_t top = 0;
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t j = top; j < n_bins_; ++j)
      if (w_[k * n_bins_ + j]) top = j;
  const int H = std::max(8, std::min<int>(p_.half_width_bins, static_cast<int>(top / 10)));
  if (!(u > 0) || !(dt > 0) || n < 16 || n_bins_ < static_cast<std::size_t>(H + 1)) {
    r.passages_hz = r.autocorrelation_hz = Measured::unresolved("beam: needs a wave speed and at least 16 columns");
    return r;
  }
  const double shift = 1.0 / (u * stride_);  // stored columns per bin along the wave
  const auto smooth_n = static_cast<std::size_t>(std::max(1.0, std::round(p_.smoothing_s / dt)));
  std::size_t nfft = 1;
  while (nfft < n) nfft *= 2;
  std::vector<double> f_heights, f_errors, spans;
  std::vector<HeightAcf> acfs;
  const std::vector<double> rate_kernel = gaussian_derivative(std::max(1.0, p_.rate_smoothing_s / dt));
  const double bartlett = bartlett_factor(rate_kernel);
  Eigen::FFT<double> fft;
  for (std::size_t jr = H; jr + H < n_bins_; jr += 2 * H + 1) {
    const std::vector<double> b = beam(jr, shift, H);
    std::vector<std::size_t> defined;
    for (std::size_t k = 0; k < n; ++k)
      if (std::isfinite(b[k])) defined.push_back(k);
    if (defined.size() < 0.3 * n) continue;
    ++r.reference_heights;
    // Gaps bridged linearly (a straight bridge has no minimum), then a centred box of smooth_n samples.
    std::vector<double> filled(n);
    std::size_t d = 0;
    for (std::size_t k = 0; k < n; ++k) {
      while (d + 1 < defined.size() && defined[d + 1] <= k) ++d;
      const std::size_t a = defined[d];
      if (k <= a || d + 1 >= defined.size()) {
        filled[k] = b[k <= a ? a : defined.back()];
      } else {
        const std::size_t c = defined[d + 1];
        filled[k] = b[a] + (b[c] - b[a]) * static_cast<double>(k - a) / static_cast<double>(c - a);
      }
    }
    std::vector<double> smooth(n, 0.0), prefix(n + 1, 0.0);
    for (std::size_t k = 0; k < n; ++k) prefix[k + 1] = prefix[k] + filled[k];
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t lo = k >= smooth_n / 2 ? k - smooth_n / 2 : 0, hi = std::min(n, lo + smooth_n);
      smooth[k] = (prefix[hi] - prefix[lo]) / static_cast<double>(hi - lo);
    }
    // The drain's slow change of the mean flow (the column speeding up as the flowing zone grows) is
    // removed by a centred box mean over T/3 before the minima are found; otherwise it sets the range.
    const std::size_t trend_n = std::max<std::size_t>(3, n / 3);
    std::vector<double> detrended(n);
    {
      std::vector<double> ps(n + 1, 0.0);
      for (std::size_t k = 0; k < n; ++k) ps[k + 1] = ps[k] + smooth[k];
      for (std::size_t k = 0; k < n; ++k) {
        const std::size_t lo = k >= trend_n / 2 ? k - trend_n / 2 : 0, hi = std::min(n, lo + trend_n);
        detrended[k] = smooth[k] - (ps[hi] - ps[lo]) / static_cast<double>(hi - lo);
      }
    }
    // Passages: the beam's deep minima (the bands) where it is defined.
    std::vector<double> on;
    for (std::size_t k : defined) on.push_back(detrended[k]);
    const double range = quantile(on, 0.95) - quantile(on, 0.05);
    // The smoothed beam's own noise, from the raw beam's differences: over 2 samples, σ² = var(b_{k+2} −
    // b_k)/2; over 1, the neighbours' correlation ρ₁ = 1 − var(b_{k+1} − b_k)/(2σ²) (a beam's line falls
    // between columns, so neighbours share an interpolated column and nothing further apart does);
    // then the box of n = smooth_n samples has σ_n² = σ² (n + 2(n − 1) ρ₁)/n². Differences over one or
    // two samples hold no band (bands last tenths of a second). (What the smoothing removed, over
    // sqrt(n), underestimated it by 1.7x where n is small: at E = 1e4 the rule samples every 0.02 s,
    // n = 3, and speckle alone gave passages in 40 of 40 seeds.) A passage must also stand
    // `noise_prominence` of these out (a height no band has reached holds only noise, whose P95 − P5
    // is small).
    std::vector<double> d1, d2;
    for (std::size_t i = 0; i + 1 < defined.size(); ++i) {
      const std::size_t k = defined[i];
      if (defined[i + 1] == k + 1) d1.push_back(b[k + 1] - b[k]);
      if (i + 2 < defined.size() && defined[i + 2] == k + 2) d2.push_back(b[k + 2] - b[k]);
    }
    double noise = 0;
    if (!d1.empty() && !d2.empty()) {
      const double var = 0.5 * std::pow(mad_sigma(d2), 2);
      const double rho1 = var > 0 ? std::clamp(1.0 - 0.5 * std::pow(mad_sigma(d1), 2) / var, 0.0, 1.0) : 0.0;
      const double nn = static_cast<double>(smooth_n);
      noise = std::sqrt(var * (nn + 2 * (nn - 1) * rho1)) / nn;
    }
    const double prominence = std::max(p_.prominence_fraction * range, p_.noise_prominence * noise);
    std::vector<std::size_t> minima;
    if (prominence > 0)
      for (std::size_t k : deep_minima(detrended, prominence))
        if (std::isfinite(b[k])) minima.push_back(k);
    if (minima.size() >= 3) {
      // f_r = (n − 1)/(t_last − t_first), its own error from the scatter of the n − 1 intervals:
      // σ_r = f_r · cv / sqrt(n − 1) (cv = std/mean of the intervals; one interval: half of f_r).
      const double span = static_cast<double>(minima.back() - minima.front()) * dt;
      const double f_r = static_cast<double>(minima.size() - 1) / span;
      std::vector<double> iv;
      for (std::size_t i = 1; i < minima.size(); ++i) iv.push_back(static_cast<double>(minima[i] - minima[i - 1]) * dt);
      double mean, sd;
      mean_std(iv, mean, sd);
      f_heights.push_back(f_r);
      f_errors.push_back(iv.size() >= 2 ? f_r * (sd / mean) / std::sqrt(static_cast<double>(iv.size())) : 0.5 * f_r);
      spans.push_back(span);
    }
    // Autocorrelation of the beam's rate of change, smoothed by a Gaussian of σ = `rate_smoothing_s`
    // (the bands' rise and fall; a slow trend has none), over the defined samples: R(τ) = Σ d_k
    // d_{k+τ} / N(τ), N(τ) the defined pairs, through the power spectrum (Wiener–Khinchin,
    // zero-padded to 2 nfft). Its gain ∝ f e^{−(2π f σ)²/2} peaks at 1/(2πσ) = 3.2 Hz, passes the bands
    // (0.3–5 Hz) and cuts the white speckle above ~10 Hz, with no null in between. The difference over
    // ±1 sample of the box-smoothed beam used first weighed the speckle up to the box's cut-off (gain
    // ∝ f), and at E = 1e4 (soft, broad bands) the repeat a person sees stood at 0.125 in it, below the
    // noise. The level itself is no better: the trend's T/3 box leaves a rebound near 2T/9 in it.
    std::vector<double> dd(2 * nfft, 0.0), gg(2 * nfft, 0.0);
    double dmean = 0;
    std::size_t n_diff = 0;
    const std::size_t reach = rate_kernel.size() / 2;
    for (std::size_t k : defined) {
      if (k < reach || k + reach >= n) continue;
      double v = 0;
      for (std::size_t i = 0; i < rate_kernel.size(); ++i) v += rate_kernel[i] * filled[k + reach - i];
      dd[k] = v;
      gg[k] = 1.0;
      dmean += v;
      ++n_diff;
    }
    if (n_diff < 16) continue;
    dmean /= static_cast<double>(n_diff);
    for (std::size_t k = 0; k < n; ++k)
      if (gg[k] > 0) dd[k] -= dmean;
    std::vector<double> ss(2 * nfft, 0.0);
    double smean = 0;
    for (std::size_t k = 0; k < n; ++k)
      if (gg[k] > 0) smean += detrended[k];
    smean /= static_cast<double>(n_diff);
    for (std::size_t k = 0; k < n; ++k)
      if (gg[k] > 0) ss[k] = detrended[k] - smean;
    std::vector<std::complex<double>> sd, sg, sl;
    fft.fwd(sd, dd);
    fft.fwd(sg, gg);
    fft.fwd(sl, ss);
    for (auto* spectrum : {&sd, &sg, &sl})
      for (auto& x : *spectrum) x = std::norm(x);
    std::vector<double> rd, rg, rl;
    fft.inv(rd, sd);
    fft.inv(rg, sg);
    fft.inv(rl, sl);
    if (!(rd[0] > 0) || !(rl[0] > 0)) continue;
    // This height's products in units of its own variance, and its pair counts, for the pool.
    const double var = rd[0] / rg[0];
    HeightAcf h;
    const double level_var = rl[0] / rg[0];
    h.products.resize(n / 2);
    h.level_products.resize(n / 2);
    h.pairs.resize(n / 2);
    for (std::size_t lag = 0; lag < n / 2; ++lag) {
      h.products[lag] = rd[lag] / var;
      h.level_products[lag] = rl[lag] / level_var;
      h.pairs[lag] = std::max(0.0, rg[lag]);
    }
    acfs.push_back(std::move(h));
  }
  if (r.reference_heights == 0) {
    r.passages_hz = r.autocorrelation_hz =
        Measured::unresolved("beam: no reference height lies in the flowing region for 30 % of the record");
    return r;
  }
  // Passages: the median over heights. The heights see the same bands, so their errors are not
  // averaged down: σ = max(scatter of f_r over heights 1.2533 std/sqrt(n_r), median σ_r)
  // ⊕ f τ / span (the timing of a passage ~ the smoothing τ).
  const double T = r.record_s;
  if (f_heights.empty()) {
    r.passages_hz = Measured::unresolved("passages: no reference height saw 3 bands (needs ≥ 2 periods in the " + fmt(T) +
                                         " s record)");
  } else {
    const double f = median_of(f_heights);
    const double tau = static_cast<double>(smooth_n) * dt;
    double scatter = 0;
    if (f_heights.size() >= 2) {
      double m, sd;
      mean_std(f_heights, m, sd);
      scatter = 1.2533 * sd / std::sqrt(static_cast<double>(f_heights.size()));
    }
    r.passages_hz = Measured::of(f, std::hypot(std::max(scatter, median_of(f_errors)), f * tau / median_of(spans)));
  }
  // Autocorrelation: the heights' products pooled (pooled_repeat), its first repeat; the heights see
  // the same train, so each must not carry it alone: leaving any one height out must still repeat.
  // Their leave-one-out lags give the jackknife error, ⊕ one lag step.
  if (acfs.size() < 2) {
    r.autocorrelation_hz = Measured::unresolved(
        "autocorrelation: " + std::to_string(acfs.size()) + " height(s) in the flowing region for 30 % of the " +
        fmt(T) + " s record (needs two)");
    return r;
  }
  const double lag_all = pooled_repeat(acfs, acfs.size(), bartlett);
  if (!std::isfinite(lag_all)) {
    r.autocorrelation_hz = Measured::unresolved(
        "autocorrelation: the " + std::to_string(acfs.size()) + " heights' pooled autocorrelation does not repeat within half the " +
        fmt(T) + " s record (needs 2 periods, and a first maximum after the first negative value of 0.15 and 2.5 "
        "standard errors of speckle)");
    return r;
  }
  std::vector<double> lag_without;
  for (std::size_t skip = 0; skip < acfs.size(); ++skip) {
    const double lag = pooled_repeat(acfs, skip, bartlett);
    if (!std::isfinite(lag)) {
      r.autocorrelation_hz = Measured::unresolved(
          "autocorrelation: the repeat at " + fmt(lag_all * dt) + " s rests on one height (without height " +
          std::to_string(skip + 1) + " of " + std::to_string(acfs.size()) + " the rest do not repeat)");
      return r;
    }
    lag_without.push_back(lag);
  }
  // Jackknife: σ² = (n − 1)/n Σ (ℓ_i − ℓ̄)².
  double mean_lag, sd_lag;
  mean_std(lag_without, mean_lag, sd_lag);
  const double nh = static_cast<double>(acfs.size());
  const double jack = std::sqrt((nh - 1) * (nh - 1) / nh) * sd_lag;  // sd uses n − 1
  const double f = 1.0 / (lag_all * dt);
  r.autocorrelation_hz = Measured::of(f, f * std::hypot(jack, 1.0) / lag_all);
  return r;
}

Measured combine_frequencies(const Measured& fp, const Measured& fa) {
  if (fp.resolved && fa.resolved && std::abs(fp.value - fa.value) <= 2.0 * std::hypot(fp.error, fa.error)) {
    const double wp = 1.0 / (fp.error * fp.error), wa = 1.0 / (fa.error * fa.error);
    return Measured::of((wp * fp.value + wa * fa.value) / (wp + wa),
                        std::hypot(1.0 / std::sqrt(wp + wa), 0.5 * (fp.value - fa.value)));
  }
  if (fp.resolved && fa.resolved)
    return Measured::unresolved("estimators disagree (passages " + fmt(fp.value) + " ± " + fmt(fp.error) +
                                " Hz vs autocorrelation " + fmt(fa.value) + " ± " + fmt(fa.error) + " Hz)");
  if (fp.resolved) return Measured::unresolved("only the passages resolved (" + fa.reason + ")");
  if (fa.resolved) return Measured::unresolved("only the autocorrelation resolved (" + fp.reason + ")");
  return Measured::unresolved(fp.reason + "; " + fa.reason);
}

}  // namespace silo::analysis
