#include "analysis/wave_tracker.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "analysis/front_statistics.h"
#include "analysis/peak.h"
#include "analysis/ridges.h"

namespace silo::analysis {

namespace {
constexpr std::size_t kMaxIntervals = 4096;

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

// u bins/sample → m/s.
Measured to_speed(const Measured& u, double bin_m, double dt_s) {
  if (!u.resolved) return u;
  return Measured::of(u.value * bin_m / dt_s, u.error * bin_m / dt_s);
}
}  // namespace

WaveTracker::WaveTracker(std::vector<double> heights_m, TrackerConfig config)
    : cfg_(config),
      heights_m_(std::move(heights_m)),
      bin_m_(heights_m_.size() >= 2 ? (heights_m_.back() - heights_m_.front()) / (heights_m_.size() - 1) : 1.0),
      anomaly_(heights_m_.size(), cfg_.mean_time_constant_samples, cfg_.scale_floor_fraction),
      linker_(cfg_, bin_m_),
      global_(heights_m_.size(), cfg_) {
  if (heights_m_.size() < 8 || !(bin_m_ > 0)) throw std::invalid_argument("WaveTracker: need at least 8 increasing height bins");
  const std::size_t nb = heights_m_.size();
  stack_ = std::make_unique<SlantStack>(nb, cfg_.stack_bins, cfg_.min_bins_per_sample, cfg_.max_bins_per_sample,
                                        cfg_.speed_grid_ratio);
  lag_ = std::make_unique<LagCorrelation>(nb, cfg_.height_groups, cfg_.max_lag_samples, cfg_.min_lag_separation_bins);
  spectrum_ = std::make_unique<WelchSpectrum>(nb, cfg_.fft_size);
  const std::size_t history =
      std::max({stack_->history_needed(), lag_->history_needed(), spectrum_->history_needed()}) + 1;
  ring_ = std::make_unique<ColumnRing>(history, nb);
  weight_ring_ = std::make_unique<ColumnRing>(history, nb);
  if (cfg_.region == FieldRegion::Static && cfg_.causal_speed_m_per_s > 0 && cfg_.detrend_half_window_samples > 0)
    first_arrival_ = std::make_unique<FirstArrival>(heights_m_, cfg_.causal_origin_height_m, cfg_.causal_origin_time_s,
                                                    cfg_.causal_speed_m_per_s, cfg_.min_amplitude_m_per_s);
  if (cfg_.beam_frequency) beam_ = std::make_unique<BeamHistory>(heights_m_.size());
}

void WaveTracker::add_column(const Column& column) { add_column(column.time_s, column.vy_m_per_s); }

void WaveTracker::add_column(double time_s, std::span<const double> vy) {
  if (vy.size() != heights_m_.size()) throw std::invalid_argument("WaveTracker::add_column: wrong column size");
  if (columns_ > 0 && intervals_.size() < kMaxIntervals) intervals_.push_back(time_s - last_time_);
  last_time_ = time_s;
  ++columns_;
  vy_.assign(vy.begin(), vy.end());
  anomaly_.update(vy_, a_, z_);
  if (columns_ <= cfg_.warmup_samples) std::fill(z_.begin(), z_.end(), 0.0);
  if (!cfg_.track_global_field) track(time_s, z_, a_);
  // Global estimators: their column z_c (clipped, masked; global_field.h), once it is ready.
  pending_times_.push_back(time_s);
  if (!global_.push(vy_, a_, z_, zc_, weight_)) return;
  const double column_time_s = pending_times_.front();
  pending_times_.pop_front();
  // With track_global_field the fronts are found in the same (delayed) field the estimators read.
  if (cfg_.track_global_field) track(column_time_s, zc_, global_.residual_m_per_s());
  if (first_arrival_) first_arrival_->add(column_time_s, global_.residual_m_per_s());
  if (beam_) beam_->add(global_.vy_m_per_s(), weight_);
  ring_->push(zc_);
  weight_ring_->push(weight_);
  stack_->add(*ring_, *weight_ring_);
  lag_->add(*ring_, *weight_ring_);
  spectrum_->add(*ring_);
}

void WaveTracker::track(double time_s, const std::vector<double>& z, const std::vector<double>& a) {
  // Fronts: ridges of both polarities, linked into tracks.
  ++tracked_columns_;
  const RidgeParams rp{cfg_.threshold, cfg_.prominence_bins, cfg_.suppression_bins, cfg_.smooth_bins,
                       cfg_.min_amplitude_m_per_s};
  const double h0 = heights_m_.front();
  std::vector<Ridge> pos, neg;
  if (tracked_columns_ > cfg_.warmup_samples) {
    pos = detect_ridges(z, a, +1, h0, bin_m_, rp);
    neg = detect_ridges(z, a, -1, h0, bin_m_, rp);
  }
  detections_ += static_cast<std::int64_t>(pos.size() + neg.size());
  linker_.add(time_s, pos, neg);
}

std::vector<LiveFront> WaveTracker::live_fronts() const { return linker_.live_fronts(); }

double WaveTracker::sample_interval() const { return intervals_.empty() ? kNaN : median_of(intervals_); }

void WaveTracker::frequency_from_beams(WaveReport& r) const {
  // Beams of raw vy along the measured speed (wave_beam.h); a frequency only when the passages and the
  // spectrum agree, |f1 − f2| ≤ 2 sqrt(σ1² + σ2²), with half their difference added to the error as for
  // the speed.
  if (!r.speed_m_per_s.resolved) {
    const std::string why = "the beams need the wave speed (" + r.speed_m_per_s.reason + ")";
    r.passage_frequency_hz = r.spectral_frequency_hz = r.frequency_hz = Measured::unresolved(why);
    return;
  }
  const double dt = r.sample_interval_s;
  const BeamFrequency b = beam_->measure(r.speed_m_per_s.value * dt / bin_m_, dt);
  r.passage_frequency_hz = b.passages_hz;
  r.spectral_frequency_hz = b.autocorrelation_hz;
  r.beam_reference_heights = b.reference_heights;
  r.frequency_hz = combine_frequencies(r.passage_frequency_hz, r.spectral_frequency_hz);
  if (!r.frequency_hz.resolved) r.notes.push_back("frequency unresolved: " + r.frequency_hz.reason);
  r.notes.push_back("frequency from " + std::to_string(b.reference_heights) + " beams of vy along c over a " + fmt(b.record_s) +
                    " s record: passages need 3 bands at a height (2 periods), the spectrum 3 periods in the record");
}

void WaveTracker::frequency_from_fronts(WaveReport& r, const std::vector<const Front*>& dom, bool global_ok,
                                        const std::string& no_front_reason) const {
  const double dt = r.sample_interval_s;
  if (!global_ok) {
    r.passage_frequency_hz = r.spectral_frequency_hz = Measured::unresolved(no_front_reason);
  } else {
    r.passage_frequency_hz = dom.empty() ? Measured::unresolved(no_front_reason)
                                         : passage_frequency(dom, r.reference_height_m, dt, cfg_.min_fronts_for_frequency);
    if (dom.size() < 2 && cfg_.speed_needs_fronts) {
      r.spectral_frequency_hz = Measured::unresolved("spectral frequency: needs at least two fronts");
    } else {
      const Measured f = spectrum_->estimate_cycles_per_sample();
      r.spectral_frequency_hz = f.resolved ? Measured::of(f.value / dt, f.error / dt) : f;
    }
  }
  // The frequency: where both the passages and the spectrum resolve one, only if they agree,
  // |f1 − f2| ≤ 2 sqrt(σ1² + σ2²) (then their inverse-variance mean); else the one that resolved.
  const Measured& fp = r.passage_frequency_hz;
  const Measured& fs = r.spectral_frequency_hz;
  if (fp.resolved && fs.resolved) {
    if (std::abs(fp.value - fs.value) <= 2.0 * std::hypot(fp.error, fs.error)) {
      const double wp = 1.0 / (fp.error * fp.error), ws = 1.0 / (fs.error * fs.error);
      r.frequency_hz = Measured::of((wp * fp.value + ws * fs.value) / (wp + ws), 1.0 / std::sqrt(wp + ws));
    } else {
      r.frequency_hz = Measured::unresolved("estimators disagree (passages " + fmt(fp.value) + " ± " + fmt(fp.error) +
                                            " Hz vs spectrum " + fmt(fs.value) + " ± " + fmt(fs.error) + " Hz)");
      r.notes.push_back("frequency unresolved: " + r.frequency_hz.reason);
    }
  } else {
    r.frequency_hz = fp.resolved ? fp : fs;
    if (fp.resolved && !fs.resolved)
      r.notes.push_back("frequency from passages only: the spectrum needs " + std::to_string(cfg_.fft_size) +
                        " samples (" + fmt(cfg_.fft_size * dt) + " s) and a clear peak (" + fs.reason + ")");
  }
}

WaveReport WaveTracker::report() const {
  WaveReport r;
  r.kind = cfg_.region == FieldRegion::Flowing ? "flow" : "static_front";
  r.n_columns = columns_;
  r.sample_interval_s = sample_interval();
  r.bin_height_m = bin_m_;
  const double dt = r.sample_interval_s;
  r.max_trackable_speed_m_per_s = cfg_.max_bins_per_sample * bin_m_ / dt;
  r.n_detections = detections_;
  r.n_orphan_strong_detections = linker_.orphan_strong();
  r.fronts = linker_.fronts();

  // Dominant polarity: more fronts; ties go to more detections on them.
  int npos = 0, nneg = 0, ppos = 0, pneg = 0;
  for (const Front& f : r.fronts) (f.polarity > 0 ? npos : nneg) += 1, (f.polarity > 0 ? ppos : pneg) += f.n_points;
  r.n_fronts_positive = npos;
  r.n_fronts_negative = nneg;
  r.dominant_polarity = (npos == 0 && nneg == 0) ? 0 : (npos > nneg || (npos == nneg && ppos >= pneg)) ? +1 : -1;
  std::vector<const Front*> dom;
  for (const Front& f : r.fronts)
    if (f.polarity == r.dominant_polarity) dom.push_back(&f);
  r.n_fronts = static_cast<int>(dom.size());

  // Why there is no speed, if there is none.
  std::string no_front_reason;
  if (!(dt > 0)) {
    no_front_reason = "fewer than two columns";
  } else if (dom.empty() && !cfg_.speed_needs_fronts) {
    no_front_reason = "no single front followed through the speckle (the whole-field estimators need none)";
  } else if (dom.empty()) {
    if (r.n_orphan_strong_detections >= 3) {
      no_front_reason = "unresolved: " + std::to_string(r.n_orphan_strong_detections) +
                        " strong ridges did not persist between samples; fronts faster than " +
                        fmt(r.max_trackable_speed_m_per_s) + " m/s (" + fmt(cfg_.max_bins_per_sample) +
                        " bins per sample at " + fmt(dt) + " s) cannot be followed: sampling too coarse";
    } else {
      no_front_reason = "no upward-travelling fronts found";
    }
  }
  if (!no_front_reason.empty()) r.notes.push_back(no_front_reason);
  if (std::isfinite(cfg_.expected_speed_m_per_s) && cfg_.expected_speed_m_per_s > r.max_trackable_speed_m_per_s)
    r.notes.push_back("expected speed " + fmt(cfg_.expected_speed_m_per_s) + " m/s exceeds the trackable " +
                      fmt(r.max_trackable_speed_m_per_s) + " m/s: sample more finely");

  r.front_speed_m_per_s = dom.empty() ? Measured::unresolved(no_front_reason) : mean_front_speed(dom);

  // Global speed (never without at least one confirmed front, unless the region's fronts are not
  // trackable one by one, as in the flowing column's speckle: TrackerConfig::speed_needs_fronts).
  const bool global_ok = !dom.empty() || !cfg_.speed_needs_fronts;
  if (!global_ok) {
    r.slant_stack_speed_m_per_s = r.lag_speed_m_per_s = r.speed_m_per_s = Measured::unresolved(no_front_reason);
  } else {
    const double u_floor = cfg_.min_front_speed_m_per_s * dt / bin_m_;
    const double u_ceiling = cfg_.max_front_speed_m_per_s > 0 ? cfg_.max_front_speed_m_per_s * dt / bin_m_ : 1e300;
    r.slant_stack_speed_m_per_s = to_speed(stack_->estimate_bins_per_sample(u_floor, u_ceiling), bin_m_, dt);
    r.lag_speed_m_per_s = to_speed(lag_->estimate_bins_per_sample(u_floor, u_ceiling), bin_m_, dt);
    const Measured& a = r.slant_stack_speed_m_per_s;
    const Measured& b = r.lag_speed_m_per_s;
    // A speed only when the two independent estimators, reading the same field, agree:
    // |c1 − c2| ≤ 2 sqrt(σ1² + σ2²); then the inverse-variance mean c = Σ c_i/σ_i² / Σ 1/σ_i², σ = (Σ 1/σ_i²)^(−1/2).
    if (a.resolved && b.resolved) {
      r.estimators_agree = std::abs(a.value - b.value) <= 2.0 * std::hypot(a.error, b.error);
      if (r.estimators_agree) {
        // The two estimators read the same field in different ways; half their difference is a measure of
        // what the method itself leaves open and is added to the statistical error:
        //   σ = sqrt(1/(Σ 1/σ_i²) + ((c1 − c2)/2)²)
        // (without it, replicas of the default scene scattered 2.2x the reported error; docs/analysis.md).
        const double wa = 1.0 / (a.error * a.error), wb = 1.0 / (b.error * b.error);
        r.speed_m_per_s = Measured::of((wa * a.value + wb * b.value) / (wa + wb),
                                       std::hypot(1.0 / std::sqrt(wa + wb), 0.5 * (a.value - b.value)));
      } else {
        r.speed_m_per_s = Measured::unresolved("estimators disagree (slant stack " + fmt(a.value) + " ± " + fmt(a.error) +
                                               " m/s vs lag correlation " + fmt(b.value) + " ± " + fmt(b.error) + " m/s)");
        r.notes.push_back("speed unresolved: " + r.speed_m_per_s.reason);
      }
    } else {
      r.speed_m_per_s = Measured::unresolved(std::string("only one estimator resolved (") + (a.resolved ? b.reason : a.reason) + ")");
      if (!a.resolved && !b.resolved) r.speed_m_per_s = Measured::unresolved(a.reason + "; " + b.reason);
      r.notes.push_back("speed unresolved: " + r.speed_m_per_s.reason);
    }
  }

  if (r.speed_m_per_s.resolved) r.speed_over_c0 = r.speed_m_per_s.value / cfg_.expected_speed_m_per_s;
  if (first_arrival_) {
    r.first_arrival_speed_m_per_s = first_arrival_->speed_m_per_s();
    r.first_arrival_heights = static_cast<std::int64_t>(first_arrival_->arrivals());
  } else {
    r.first_arrival_speed_m_per_s = Measured::unresolved("first arrival: measured for the static front only");
  }
  if (cfg_.region == FieldRegion::Flowing && (r.speed_m_per_s.resolved || !dom.empty()))
    r.notes.push_back("errors are this run's own; over 5 replicas of the default scene (10 s) the speed and the frequency "
                      "scattered within them, and 2 of the 5 resolved neither (silo run --replicas N measures the spread; "
                      "docs/analysis.md)");

  // Frequency and wavelength from the dominant fronts.
  r.reference_height_m = reference_height(dom, heights_m_);
  if (beam_) {
    frequency_from_beams(r);
  } else {
    frequency_from_fronts(r, dom, global_ok, no_front_reason);
  }
  if (r.speed_m_per_s.resolved && r.frequency_hz.resolved) {
    // λ = c / f,  σ_λ = λ sqrt((σ_c/c)² + (σ_f/f)²).
    const double lam = r.speed_m_per_s.value / r.frequency_hz.value;
    r.wavelength_m = Measured::of(lam, lam * std::hypot(r.speed_m_per_s.error / r.speed_m_per_s.value,
                                                        r.frequency_hz.error / r.frequency_hz.value));
  } else {
    r.wavelength_m = Measured::unresolved(!r.speed_m_per_s.resolved ? r.speed_m_per_s.reason : r.frequency_hz.reason);
  }
  r.spacing_wavelength_m = dom.empty() ? Measured::unresolved(no_front_reason) : front_spacing(dom, r.reference_height_m);
  // The list (not the counts or the statistics above) is capped by significance: the fronts with the most
  // detections, in id order.
  if (r.fronts.size() > cfg_.max_fronts_listed) {
    std::vector<Front> kept = r.fronts;
    std::stable_sort(kept.begin(), kept.end(), [](const Front& a, const Front& b) { return a.n_points > b.n_points; });
    kept.resize(cfg_.max_fronts_listed);
    std::sort(kept.begin(), kept.end(), [](const Front& a, const Front& b) { return a.id < b.id; });
    r.notes.push_back("fronts lists the " + std::to_string(kept.size()) + " of " + std::to_string(r.fronts.size()) +
                      " fronts with the most detections");
    r.fronts = std::move(kept);
  }
  return r;
}

WaveReport analyze_spacetime(const SpacetimeField& field, const TrackerConfig& config) {
  const std::size_t nh = field.n_heights();
  if (nh < 8 || field.vy_m_per_s.size() != field.n_times() * nh) {
    // Not a usable field: say so instead of throwing (silo analyze reports it).
    WaveReport r;
    const std::string why = nh < 8 ? "the field has fewer than 8 height bins" : "vy is not [time × height]";
    r.notes.push_back(why);
    for (Measured* m : {&r.front_speed_m_per_s, &r.slant_stack_speed_m_per_s, &r.lag_speed_m_per_s, &r.speed_m_per_s,
                        &r.passage_frequency_hz, &r.spectral_frequency_hz, &r.frequency_hz, &r.wavelength_m,
                        &r.spacing_wavelength_m})
      *m = Measured::unresolved(why);
    return r;
  }
  WaveTracker tracker(field.height_m, config);
  for (std::size_t k = 0; k < field.n_times(); ++k)
    tracker.add_column(field.time_s[k], std::span<const double>(field.vy_m_per_s.data() + k * nh, nh));
  return tracker.report();
}

}  // namespace silo::analysis
