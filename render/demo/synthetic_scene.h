// A synthetic silo scene for the timing tool and the render tests: discs on a triangular lattice
// filling the silo from the floor, a vertical velocity with upward-travelling waves
//   vy(y, t) = -v0 - a * max(0, sin(2π (y / λ - f t)))   (slow-downs travel up at c = λ f),
// the matching spacetime field, and the fronts (lines y = λ (f t - n), i.e. speed c) it implies.
#pragma once
#include <algorithm>
#include <cmath>

#include "render/frame_input.h"

namespace silo::render::demo {

struct SyntheticWaves {
  double v0_m_per_s = 0.4;    // mean downward speed
  double a_m_per_s = 1.2;     // wave amplitude
  double lambda_m = 60.0;     // wavelength
  double f_hz = 0.5;          // frequency (speed = lambda * f = 30 m/s)
  double vy(double y_m, double t_s) const {
    const double s = std::sin(2.0 * 3.14159265358979323846 * (y_m / lambda_m - f_hz * t_s));
    return -v0_m_per_s - a_m_per_s * std::max(0.0, s);
  }
};

// Fills in with n discs of diameter d on a triangular lattice in a width_m-wide silo, at time t_s,
// plus a spacetime field sampled every dt_s from 0 to t_s and the fronts alive so far.
inline void make_synthetic_scene(FrameInput* in, int n, double t_s, double dt_s = 0.02, double d_m = 1.0,
                                 const SyntheticWaves& w = {}) {
  in->time_s = t_s;
  in->x_m.clear();
  in->y_m.clear();
  in->vy_m_per_s.clear();
  in->radius_m.clear();
  const double r = 0.5 * d_m, row_h = d_m * std::sqrt(3.0) / 2.0;
  const int per_row = static_cast<int>(std::floor((in->width_m - d_m) / d_m)) + 1;
  for (int k = 0; k < n; ++k) {
    const int row = k / per_row, col = k % per_row;
    const double x = r + col * d_m + (row % 2 ? 0.5 * r : 0.0);
    const double y = r + row * row_h;
    in->x_m.push_back(x);
    in->y_m.push_back(y);
    in->vy_m_per_s.push_back(w.vy(y, t_s));
    in->radius_m.push_back(r);
  }
  const double top = in->y_m.empty() ? in->width_m : in->y_m.back() + r;
  SpacetimeField& f = in->spacetime;
  f.times_s.clear();
  f.heights_m.clear();
  f.vy_m_per_s.clear();
  const int nh = std::max(1, static_cast<int>(top / 2.0));
  for (int j = 0; j < nh; ++j) f.heights_m.push_back((j + 0.5) * top / nh);
  for (int i = 0; i * dt_s <= t_s + 1e-12; ++i) {
    const double t = i * dt_s;
    f.times_s.push_back(t);
    for (double h : f.heights_m) f.vy_m_per_s.push_back(w.vy(h, t));
  }
  // Front n: the rising edge of each slow-down, y = λ (f t - n), born at y = 0 at t = n / f.
  in->fronts.clear();
  const double c = w.lambda_m * w.f_hz;
  for (int k = 0; k / w.f_hz <= t_s; ++k) {
    FrontMark m;
    m.id = k + 1;
    m.birth_time_s = k / w.f_hz;
    m.birth_height_m = 0.0;
    m.speed_m_per_s = c;
    m.speed_err_m_per_s = 0.4;
    const double h_now = c * (t_s - m.birth_time_s);
    m.live = h_now <= top;
    m.last_time_s = m.live ? t_s : m.birth_time_s + top / c;
    m.current_height_m = m.live ? h_now : kNaN;
    in->fronts.push_back(m);
  }
  in->labels.gravity_g = 1.0;
  in->labels.youngs_modulus_pa = 1e5;
  in->labels.outlet_width_m = in->outlet_width_m;
  in->labels.gamma = 0.0123;
  in->labels.speed_m_per_s = c;
  in->labels.speed_err_m_per_s = 0.35;
  in->labels.frequency_hz = w.f_hz;
  in->labels.frequency_err_hz = 0.02;
  in->spacetime.vmin_m_per_s = -2.0;
  in->spacetime.vmax_m_per_s = 2.0;
}

}  // namespace silo::render::demo
