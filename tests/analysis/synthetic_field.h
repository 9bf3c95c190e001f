// Synthetic spacetime fields with known answers, for the tracker tests.
//
// vy(t, y) = mean(y, t) + Σ_f A_f g_f(t, y) + noise, with each front a Gaussian bump in height
//   g_f = exp(−(y − y_f(t))² / (2 w²)) · exp(−(y_f(t) − y_b)/L),   y_f(t) = y_b + c (t − t_b)  for t ≥ t_b
// (absent before its birth and once it leaves the column), L = ∞ for no attenuation, and white
// Gaussian noise of standard deviation σ (a fixed seed, so every run is the same).
#pragma once
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <vector>

#include "analysis/spacetime.h"

namespace silo::analysis::testing {

// One synthetic front.
struct SynthFront {
  double birth_time_s = 0;
  double birth_height_m = 0;
  double speed_m_per_s = 100;
  double amplitude_m_per_s = 0.1;  // signed
  double width_m = 2.0;            // Gaussian σ in height
  double attenuation_length_m = std::numeric_limits<double>::infinity();
};

// Geometry and sampling of a synthetic field.
struct SynthGrid {
  int n_bins = 160;
  double bin_m = 1.0;
  int n_times = 1200;
  double dt_s = 1e-3;
  double t0_s = 0.0;
};

// A regular train: n fronts born at the bottom every period_s from first_s.
inline std::vector<SynthFront> train(int n, double first_s, double period_s, double speed, double amplitude,
                                     double width_m = 2.0, double attenuation_m = std::numeric_limits<double>::infinity()) {
  std::vector<SynthFront> f;
  for (int i = 0; i < n; ++i) f.push_back({first_s + i * period_s, 0.0, speed, amplitude, width_m, attenuation_m});
  return f;
}

// Builds the field; mean(y, t) defaults to zero.
inline SpacetimeField make_field(const SynthGrid& g, const std::vector<SynthFront>& fronts, double noise_sigma,
                                 unsigned seed = 1, std::function<double(double, double)> mean = {}) {
  SpacetimeField f;
  for (int j = 0; j < g.n_bins; ++j) f.height_m.push_back((j + 0.5) * g.bin_m);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  const double top = g.n_bins * g.bin_m;
  for (int k = 0; k < g.n_times; ++k) {
    const double t = g.t0_s + k * g.dt_s;
    f.time_s.push_back(t);
    for (int j = 0; j < g.n_bins; ++j) {
      const double y = f.height_m[j];
      double v = mean ? mean(y, t) : 0.0;
      for (const SynthFront& s : fronts) {
        if (t < s.birth_time_s) continue;
        const double yf = s.birth_height_m + s.speed_m_per_s * (t - s.birth_time_s);
        if (yf > top + 4 * s.width_m) continue;
        const double att = std::isinf(s.attenuation_length_m) ? 1.0 : std::exp(-(yf - s.birth_height_m) / s.attenuation_length_m);
        v += s.amplitude_m_per_s * att * std::exp(-(y - yf) * (y - yf) / (2 * s.width_m * s.width_m));
      }
      f.vy_m_per_s.push_back(v + noise_sigma * normal(rng));
    }
  }
  return f;
}

}  // namespace silo::analysis::testing
