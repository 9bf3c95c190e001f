#include "analysis/peak.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace silo::analysis {

double parabola_offset(double ym, double y0, double yp) {
  // Vertex of y = y0 + b x + c x²:  x* = ½ (ym − yp) / (ym − 2 y0 + yp).
  const double den = ym - 2 * y0 + yp;
  if (!(den < 0)) return 0.0;
  return std::clamp(0.5 * (ym - yp) / den, -0.5, 0.5);
}

double median_of(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  const std::size_t m = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + m, v.end());
  if (v.size() % 2 == 1) return v[m];
  const double hi = v[m];
  return 0.5 * (hi + *std::max_element(v.begin(), v.begin() + m));
}

double mad_sigma(const std::vector<double>& v) {
  const double med = median_of(v);
  std::vector<double> d(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) d[i] = std::abs(v[i] - med);
  return 1.4826 * median_of(d);
}

void mean_std(const std::vector<double>& v, double& mean, double& std) {
  mean = std = std::numeric_limits<double>::quiet_NaN();
  if (v.empty()) return;
  double s = 0;
  for (double x : v) s += x;
  mean = s / static_cast<double>(v.size());
  if (v.size() < 2) return;
  double ss = 0;
  for (double x : v) ss += (x - mean) * (x - mean);
  std = std::sqrt(ss / static_cast<double>(v.size() - 1));
}

}  // namespace silo::analysis
