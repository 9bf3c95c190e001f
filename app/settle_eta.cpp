#include "app/settle_eta.h"

#include <cmath>
#include <cstddef>
#include <cstdio>

#include "app/progress.h"

namespace silo::app {
namespace {

struct LineFit {
  double a = 0, b = 0, b_err = 0;  // y = a + b t; b's standard error
  bool ok = false;
};

// Least squares over samples [from, to).
template <class It>
LineFit fit_line(It from, It to) {
  LineFit f;
  const double n = static_cast<double>(std::distance(from, to));
  if (n < 3) return f;
  double st = 0, sy = 0;
  for (It i = from; i != to; ++i) st += i->t, sy += i->log_ke;
  const double tm = st / n, ym = sy / n;
  double stt = 0, sty = 0;
  for (It i = from; i != to; ++i) stt += (i->t - tm) * (i->t - tm), sty += (i->t - tm) * (i->log_ke - ym);
  if (!(stt > 0)) return f;
  f.b = sty / stt;
  f.a = ym - f.b * tm;
  double ss = 0;
  for (It i = from; i != to; ++i) {
    const double r = i->log_ke - (f.a + f.b * i->t);
    ss += r * r;
  }
  f.b_err = std::sqrt(ss / (n - 2) / stt);
  f.ok = true;
  return f;
}

}  // namespace

SettleEta::SettleEta(double min_window_s, double window_fraction, int min_samples)
    : min_window_s_(min_window_s), window_fraction_(window_fraction), min_samples_(min_samples) {}

void SettleEta::add(double t, double ke) {
  if (!(ke > 0) || !std::isfinite(ke) || !std::isfinite(t)) return;
  samples_.push_back({t, std::log(ke)});
  // The window's start, t - max(min, fraction t), only moves forward: what leaves it never returns.
  const double start = t - std::fmax(min_window_s_, window_fraction_ * t);
  while (samples_.size() > 1 && samples_.front().t < start) samples_.pop_front();
}

void SettleEta::reset() { samples_.clear(); }

SettleEstimate SettleEta::estimate(double target) const {
  SettleEstimate e;
  if (static_cast<int>(samples_.size()) < min_samples_) {
    e.why_unknown = "too few KE samples yet";
    return e;
  }
  const LineFit all = fit_line(samples_.begin(), samples_.end());
  const std::size_t half = samples_.size() / 2;
  const LineFit early = fit_line(samples_.begin(), samples_.begin() + static_cast<std::ptrdiff_t>(half));
  const LineFit late = fit_line(samples_.begin() + static_cast<std::ptrdiff_t>(half), samples_.end());
  if (!all.ok || !early.ok || !late.ok || !(all.b < 0)) {
    e.why_unknown = "KE not falling";
    return e;
  }
  const double halves_ratio = early.b / late.b;  // > 0 when both halves fall
  const bool steady = all.b_err < 0.2 * -all.b && early.b < 0 && late.b < 0 && halves_ratio > 1.0 / 3.0 && halves_ratio < 3.0;
  if (!steady) {
    e.why_unknown = "KE not falling steadily";
    return e;
  }
  const double now = all.a + all.b * samples_.back().t;
  e.known = true;
  e.decade_s = std::log(10.0) / -all.b;
  e.time_to_target_s = std::fmax(0.0, (std::log(target) - now) / all.b);
  return e;
}

// The settle's ETA in words: from the KE's decay when it is steady, and only if the target comes before
// the stage's end (t_end: the cap, or the extension's end); otherwise why there is none.
std::string settle_eta_text(const SettleEstimate& e, double t, double t_end, bool extended, double wall_per_simulated_s) {
  if (!e.known) return "no ETA yet (" + e.why_unknown + ")";
  char b[160];
  const double t_hit = t + e.time_to_target_s;
  if (t_hit > t_end) {
    std::snprintf(b, sizeof b, "no ETA: at its decay (10x per %.3g s) the KE reaches the target at t = %.0f s, after %s (%.0f s)",
                  e.decade_s, t_hit, extended ? "the extension's end" : "the cap", t_end);
    return b;
  }
  std::snprintf(b, sizeof b, "ETA %s (KE 10x lower every %.3g s)", format_duration(e.time_to_target_s * wall_per_simulated_s).c_str(),
                e.decade_s);
  return b;
}

}  // namespace silo::app
