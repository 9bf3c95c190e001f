#include "analysis/track_linker.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace silo::analysis {

namespace {
constexpr std::size_t kEndAmps = 3;  // detections averaged for the birth / death amplitude
double mean_of(const std::vector<double>& v) {
  return v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}
}  // namespace

bool TrackLinker::Track::line(double& a, double& b) const {
  // Least squares y = a + b τ, τ = t − t0:  b = (n Sτy − Sτ Sy) / (n Sττ − Sτ²),  a = (Sy − b Sτ) / n.
  const double den = fit.n * fit.sxx - fit.sx * fit.sx;
  if (fit.n < 2 || !(den > 1e-300)) {
    a = last_y;
    b = 0;
    return false;
  }
  b = (fit.n * fit.sxy - fit.sx * fit.sy) / den;
  a = (fit.sy - b * fit.sx) / fit.n;
  return true;
}

double TrackLinker::Track::speed_error() const {
  // σ_b² = [SSR / (n − 2)] / Σ(τ − τ̄)²,  SSR = Σ(y − ȳ)² − b² Σ(τ − τ̄)².
  if (fit.n < 3) return kNaN;
  const double sxx = fit.sxx - fit.sx * fit.sx / fit.n;
  const double syy_c = fit.syy - fit.sy * fit.sy / fit.n;
  const double sxy = fit.sxy - fit.sx * fit.sy / fit.n;
  if (!(sxx > 0)) return kNaN;
  const double b = sxy / sxx;
  const double ssr = std::max(0.0, syy_c - b * sxy);
  return std::sqrt(ssr / (fit.n - 2) / sxx);
}

void TrackLinker::Track::push(double t, const Ridge& r, double strong_threshold, std::size_t max_points) {
  if (fit.n == 0) {
    t0 = t;
    first_t = t;
  }
  const double tau = t - t0, y = r.height_m;
  fit.add(tau, y);
  const double amp = std::abs(r.amplitude_m_per_s);
  if (amp > 0) atten.add(y, std::log(amp));
  max_amp = std::max(max_amp, amp);
  if (first_amps.size() < kEndAmps) first_amps.push_back(amp);
  last_amps.push_back(amp);
  if (last_amps.size() > kEndAmps) last_amps.erase(last_amps.begin());
  if (r.prominence >= strong_threshold) ++strong;
  last_t = t;
  last_y = y;
  missed = 0;
  // Trajectory: keep every stride-th point; when full, drop every other kept point and double the stride.
  if (since_kept % stride == 0) {
    trajectory.push_back({t, y, r.amplitude_m_per_s});
    if (trajectory.size() > max_points) {
      std::vector<FrontPoint> half;
      for (std::size_t i = 0; i < trajectory.size(); i += 2) half.push_back(trajectory[i]);
      trajectory.swap(half);
      stride *= 2;
      since_kept = 0;
    }
  }
  ++since_kept;
}

TrackLinker::TrackLinker(const TrackerConfig& config, double bin_m) : cfg_(config), bin_m_(bin_m) {}

bool TrackLinker::confirmable(const Track& tr) const {
  if (tr.fit.n < cfg_.min_points) return false;
  double a, b;
  if (!tr.line(a, b) || !(b > 0) || b < cfg_.min_front_speed_m_per_s) return false;
  const double span = b * (tr.last_t - tr.first_t);
  if (span < cfg_.min_span_bins * bin_m_) return false;
  if (cfg_.max_front_speed_m_per_s > 0 && b > cfg_.max_front_speed_m_per_s) return false;
  if (cfg_.causal_speed_m_per_s > 0) {
    // Born inside the reach of the outlet: h_birth ≤ h_source + c_max (t_birth − t_open).
    const double birth_h = a + b * (tr.first_t - tr.t0);
    const double reach = cfg_.causal_origin_height_m + cfg_.causal_speed_m_per_s * (tr.first_t - cfg_.causal_origin_time_s);
    if (birth_h > reach) return false;
  }
  const double err = tr.speed_error();
  return !(err > 0) || b / err >= cfg_.min_speed_significance;
}

void TrackLinker::step_polarity(double t, const std::vector<Ridge>& ridges, int polarity) {
  // Tracks of this polarity, longest first (ties: older first) — deterministic order.
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < tracks_.size(); ++i)
    if (tracks_[i].polarity == polarity) order.push_back(i);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return tracks_[a].fit.n > tracks_[b].fit.n; });
  std::vector<bool> used(ridges.size(), false);
  const double gate = cfg_.gate_bins * bin_m_;
  for (std::size_t ti : order) {
    Track& tr = tracks_[ti];
    const double elapsed = tr.missed + 1.0;  // columns since the last detection
    double lo, hi, pred;
    double a, b;
    if (tr.fit.n >= 2 && tr.line(a, b) && b > 0) {
      // Predicted height from the fitted line; a short track's speed is uncertain, so widen its gate.
      pred = a + b * (t - tr.t0);
      const double g = gate * elapsed + (tr.fit.n < 4 ? bin_m_ : 0.0);
      lo = std::max(pred - g, tr.last_y - g);
      hi = pred + g;
    } else {
      // Unknown speed: anything from just below the last height up to the fastest followed speed.
      lo = tr.last_y - gate;
      hi = tr.last_y + cfg_.max_bins_per_sample * bin_m_ * elapsed + gate;
      pred = tr.fit.n >= 2 ? tr.last_y : 0.5 * (lo + hi);
      if (tr.fit.n >= 2) hi = tr.last_y + gate * elapsed + bin_m_;  // a non-rising track may only creep
    }
    int best = -1;
    double best_d = 1e300;
    for (std::size_t k = 0; k < ridges.size(); ++k) {
      if (used[k] || ridges[k].height_m < lo || ridges[k].height_m > hi) continue;
      const double d = std::abs(ridges[k].height_m - (tr.fit.n >= 2 ? pred : tr.last_y));
      if (d < best_d) {
        best_d = d;
        best = static_cast<int>(k);
      }
    }
    if (best >= 0) {
      used[best] = true;
      tr.push(t, ridges[best], cfg_.strong_threshold, cfg_.max_trajectory_points);
      if (tr.id < 0 && confirmable(tr)) tr.id = next_id_++;
    } else {
      ++tr.missed;
    }
  }
  for (std::size_t k = 0; k < ridges.size(); ++k) {
    if (used[k]) continue;
    Track tr;
    tr.polarity = polarity;
    tr.push(t, ridges[k], cfg_.strong_threshold, cfg_.max_trajectory_points);
    tracks_.push_back(std::move(tr));
  }
}

void TrackLinker::add(double time_s, const std::vector<Ridge>& positive, const std::vector<Ridge>& negative) {
  latest_t_ = time_s;
  step_polarity(time_s, positive, +1);
  step_polarity(time_s, negative, -1);
  // End tracks that missed too many columns.
  std::vector<Track> keep;
  keep.reserve(tracks_.size());
  for (Track& tr : tracks_) {
    if (tr.missed <= cfg_.max_missed_samples) {
      keep.push_back(std::move(tr));
    } else if (tr.id >= 0) {
      finished_.push_back(to_front(tr, false));
    } else {
      orphan_strong_ += tr.strong;
    }
  }
  tracks_.swap(keep);
}

Front TrackLinker::to_front(const Track& tr, bool live) const {
  Front f;
  double a, b;
  tr.line(a, b);
  f.id = tr.id;
  f.polarity = tr.polarity;
  f.live = live;
  f.speed_m_per_s = b;
  f.speed_err_m_per_s = tr.speed_error();
  f.birth_time_s = tr.first_t;
  f.birth_height_m = a + b * (tr.first_t - tr.t0);
  f.death_time_s = tr.last_t;
  f.death_height_m = a + b * (tr.last_t - tr.t0);
  f.n_points = static_cast<int>(tr.fit.n);
  f.amplitude_m_per_s = tr.max_amp;
  f.birth_amplitude_m_per_s = mean_of(tr.first_amps);
  f.death_amplitude_m_per_s = mean_of(tr.last_amps);
  // ln|A| = α + β h  →  L = −1/β when β is negative by more than two standard errors.
  const double shh = tr.atten.sxx - tr.atten.sx * tr.atten.sx / std::max(1.0, tr.atten.n);
  if (tr.atten.n >= 4 && shh > 1e-300) {
    const double shl = tr.atten.sxy - tr.atten.sx * tr.atten.sy / tr.atten.n, sll = tr.atten.syy - tr.atten.sy * tr.atten.sy / tr.atten.n;
    const double beta = shl / shh;
    const double beta_err = std::sqrt(std::max(0.0, sll - beta * shl) / (tr.atten.n - 2) / shh);
    if (beta < 0 && -beta > 2.0 * beta_err) f.attenuation_length_m = -1.0 / beta;
  }
  f.trajectory = tr.trajectory;
  return f;
}

bool TrackLinker::too_fast(const Front& f) const {
  return cfg_.max_front_speed_m_per_s > 0 && f.speed_m_per_s > cfg_.max_front_speed_m_per_s;
}

std::vector<Front> TrackLinker::fronts() const {
  // A track confirmed at a plausible speed that ended faster than any front can be is not a front.
  std::vector<Front> out;
  for (const Front& f : finished_)
    if (!too_fast(f)) out.push_back(f);
  for (const Track& tr : tracks_)
    if (tr.id >= 0) {
      Front f = to_front(tr, true);
      if (!too_fast(f)) out.push_back(std::move(f));
    }
  std::sort(out.begin(), out.end(), [](const Front& a, const Front& b) { return a.id < b.id; });
  return out;
}

std::vector<LiveFront> TrackLinker::live_fronts() const {
  std::vector<LiveFront> out;
  for (const Track& tr : tracks_) {
    if (tr.id < 0) continue;
    double a, b;
    tr.line(a, b);
    if (cfg_.max_front_speed_m_per_s > 0 && b > cfg_.max_front_speed_m_per_s) continue;
    LiveFront lf;
    lf.id = tr.id;
    lf.polarity = tr.polarity;
    lf.speed_m_per_s = b;
    lf.speed_err_m_per_s = tr.speed_error();
    lf.birth_time_s = tr.first_t;
    lf.birth_height_m = a + b * (tr.first_t - tr.t0);
    lf.current_height_m = a + b * (latest_t_ - tr.t0);
    lf.last_time_s = tr.last_t;
    out.push_back(lf);
  }
  std::sort(out.begin(), out.end(), [](const LiveFront& a, const LiveFront& b) { return a.id < b.id; });
  return out;
}

}  // namespace silo::analysis
