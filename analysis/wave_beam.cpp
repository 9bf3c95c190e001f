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

// Bartlett's factor B = 1 + 2 Σ_{k≥1} ρ(k)² of white noise after a centred box of m samples and the
// central difference (x_{k+1} − x_{k−1})/2: ρ is the autocorrelation of that filter's impulse response.
double bartlett_factor(std::size_t m) {
  std::vector<double> h(m + 2, 0.0);
  for (std::size_t i = 0; i < m; ++i) h[i + 2] += 0.5 / m, h[i] -= 0.5 / m;
  double r0 = 0, b = 1;
  for (double x : h) r0 += x * x;
  for (std::size_t k = 1; k < h.size(); ++k) {
    double r = 0;
    for (std::size_t i = 0; i + k < h.size(); ++i) r += h[i] * h[i + k];
    b += 2 * (r / r0) * (r / r0);
  }
  return b;
}

// Lag (in samples, refined by a parabola) of the highest point of an autocorrelation's first hump above
// 0.15 after its first negative value, if it stands out of the noise; NaN otherwise (NaN entries end
// the search; a later maximum would be a multiple of the period). Against the null of speckle (white
// noise through the same smoothing and difference), R(τ) from N(τ) pairs has the standard error
// σ_R = sqrt(B / N(τ)) (Bartlett, B from bartlett_factor); the repeat must reach 2.5 σ_R. Speckle alone
// still passes that at some heights (the search over many lags), which is why the heights must also
// repeat together (measure()); the silo fields' repeats are 0.2–0.6 at 2.5–10 σ_R.
double first_acf_peak(const std::vector<double>& acf, const std::vector<double>& pairs, double bartlett) {
  std::size_t i = 1;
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
  std::vector<double> f_heights, f_errors, spans, f_acf;
  const double bartlett = bartlett_factor(smooth_n);
  Eigen::FFT<double> fft;
  int n_spectra = 0;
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
    // Autocorrelation of the smoothed beam's rate of change (the bands' sharp edges; the slow trend has
    // none), over the defined samples: R(τ) = Σ d_k d_{k+τ} / N(τ), N(τ) the defined pairs, through
    // the power spectrum (Wiener–Khinchin, zero-padded to 2 nfft).
    std::vector<double> dd(2 * nfft, 0.0), gg(2 * nfft, 0.0);
    double dmean = 0;
    for (std::size_t k : defined) {
      const std::size_t a = k > 0 ? k - 1 : k, c = k + 1 < n ? k + 1 : k;
      dd[k] = (smooth[c] - smooth[a]) / static_cast<double>(c - a);
      dmean += dd[k];
    }
    dmean /= static_cast<double>(defined.size());
    for (std::size_t k : defined) dd[k] -= dmean, gg[k] = 1.0;
    std::vector<std::complex<double>> sd, sg;
    fft.fwd(sd, dd);
    fft.fwd(sg, gg);
    for (auto& x : sd) x = std::norm(x);
    for (auto& x : sg) x = std::norm(x);
    std::vector<double> rd, rg;
    fft.inv(rd, sd);
    fft.inv(rg, sg);
    if (!(rd[0] > 0)) continue;
    std::vector<double> acf(n / 2, kNaN), pairs(n / 2, 0.0);
    for (std::size_t lag = 0; lag < n / 2; ++lag)
      if (rg[lag] >= 0.5 * rg[0]) acf[lag] = (rd[lag] / rg[lag]) / (rd[0] / rg[0]), pairs[lag] = rg[lag];
    const double lag_s = first_acf_peak(acf, pairs, bartlett);
    if (std::isfinite(lag_s)) f_acf.push_back(1.0 / (lag_s * dt));
    ++n_spectra;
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
  // Autocorrelation: the median of the heights' own repeats, once two heights have one
  // (the mean over heights blurs them: the bands' spacing drifts with height); its error from their
  // scatter (a quarter of f for a single height) ⊕ one lag step.
  if (n_spectra == 0 || f_acf.size() < std::min<std::size_t>(2, n_spectra)) {
    r.autocorrelation_hz = Measured::unresolved(
        "autocorrelation: " + std::to_string(f_acf.size()) + " of " + std::to_string(n_spectra) +
        " heights repeat within half the " + fmt(T) +
        " s record (needs two; 2 periods, and a first maximum after the first negative value of 0.15 "
        "and 2.5 standard errors of speckle)");
    return r;
  }
  const double f = median_of(f_acf);
  // The heights must repeat together: a wave train has one period up the column, speckle a random lag at
  // each height. Their median absolute deviation must be within 30 % of f.
  std::vector<double> dev;
  for (double x : f_acf) dev.push_back(std::abs(x - f));
  if (f_acf.size() >= 2 && median_of(dev) > 0.3 * f) {
    r.autocorrelation_hz = Measured::unresolved("autocorrelation: the heights' repeats disagree (median " + fmt(f) +
                                                " Hz, median deviation " + fmt(median_of(dev)) + " Hz)");
    return r;
  }
  double scatter = 0.25 * f;
  if (f_acf.size() >= 2) {
    double m, sd;
    mean_std(f_acf, m, sd);
    scatter = 1.2533 * sd / std::sqrt(static_cast<double>(f_acf.size()));
  }
  r.autocorrelation_hz = Measured::of(f, std::hypot(scatter, f * f * dt));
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
