#include "analysis/front_statistics.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "analysis/peak.h"

namespace silo::analysis {

namespace {
bool spans(const Front& f, double y) {
  return std::min(f.birth_height_m, f.death_height_m) <= y && y <= std::max(f.birth_height_m, f.death_height_m);
}
double passage_time(const Front& f, double y) { return f.birth_time_s + (y - f.birth_height_m) / f.speed_m_per_s; }
}  // namespace

Measured mean_front_speed(const std::vector<const Front*>& fronts) {
  if (fronts.empty()) return Measured::unresolved("no fronts");
  if (fronts.size() == 1) return Measured::of(fronts[0]->speed_m_per_s, fronts[0]->speed_err_m_per_s);
  std::vector<double> c;
  for (const Front* f : fronts) c.push_back(f->speed_m_per_s);
  double mean, sd;
  mean_std(c, mean, sd);
  return Measured::of(mean, sd / std::sqrt(static_cast<double>(c.size())));
}

double reference_height(const std::vector<const Front*>& fronts, const std::vector<double>& candidates) {
  double best_y = kNaN;
  int best_n = 0;
  for (double y : candidates) {
    int n = 0;
    for (const Front* f : fronts) n += spans(*f, y) ? 1 : 0;
    if (n > best_n) {
      best_n = n;
      best_y = y;
    }
  }
  return best_y;
}

Measured passage_frequency(const std::vector<const Front*>& fronts, double y_ref, double dt, int min_fronts) {
  std::vector<double> t;
  for (const Front* f : fronts)
    if (f->speed_m_per_s > 0 && spans(*f, y_ref)) t.push_back(passage_time(*f, y_ref));
  if (static_cast<int>(t.size()) < std::max(2, min_fronts))
    return Measured::unresolved("passage frequency: " + std::to_string(t.size()) + " front(s) pass the reference height, " +
                                std::to_string(std::max(2, min_fronts)) + " needed");
  std::sort(t.begin(), t.end());
  std::vector<double> d;
  for (std::size_t i = 1; i < t.size(); ++i) d.push_back(t[i] - t[i - 1]);
  const double med = median_of(d);
  if (!(med > 0)) return Measured::unresolved("passage frequency: fronts pass at the same time");
  double periods = 0;
  std::vector<double> per, m_of;
  for (double di : d) {
    const double m = di > 1.6 * med ? std::round(di / med) : 1.0;
    periods += m;
    m_of.push_back(m);
    per.push_back(di / m);
  }
  const double span = t.back() - t.front();
  const double f = periods / span;
  double mean_t, sd_t;
  mean_std(per, mean_t, sd_t);
  const double rel_t = per.size() >= 2 ? sd_t / std::sqrt(static_cast<double>(per.size())) / mean_t : 0.0;
  const double rel_dt = (dt > 0 ? dt : 0.0) / span;
  // The waves of a draining silo are not a stationary train: the frequency of the first half of the
  // passages and that of the second differ by more than their scatter says (replicas of the default
  // scene scattered 2x the interval error). Half their difference is added as a drift term:
  //   σ_f² = f² (rel_t² + rel_dt²) + ((f1 − f2)/2)²,  f_h = Σ periods_h / span_h.
  double drift = 0;
  const std::size_t half = d.size() / 2;
  if (half >= 2 && d.size() - half >= 2) {
    double p1 = 0, p2 = 0;
    for (std::size_t i = 0; i < d.size(); ++i) (i < half ? p1 : p2) += m_of[i];
    const double f1 = p1 / (t[half] - t.front()), f2 = p2 / (t.back() - t[half]);
    drift = 0.5 * std::abs(f1 - f2);
  }
  return Measured::of(f, std::hypot(f * std::hypot(rel_t, rel_dt), drift));
}

Measured front_spacing(const std::vector<const Front*>& fronts, double y_ref) {
  std::vector<std::pair<double, const Front*>> order;
  for (const Front* f : fronts)
    if (f->speed_m_per_s > 0) order.push_back({passage_time(*f, y_ref), f});
  std::sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<double> gaps;
  for (std::size_t i = 1; i < order.size(); ++i) {
    const Front& a = *order[i - 1].second;  // earlier: higher at a common time
    const Front& b = *order[i].second;
    const double t0 = std::max(a.birth_time_s, b.birth_time_s), t1 = std::min(a.death_time_s, b.death_time_s);
    if (!(t1 > t0)) continue;
    const double tm = 0.5 * (t0 + t1);
    gaps.push_back(a.height_at(tm) - b.height_at(tm));
  }
  if (gaps.size() < 2)
    return Measured::unresolved("front spacing: fewer than two pairs of consecutive fronts alive at the same time");
  double mean, sd;
  mean_std(gaps, mean, sd);
  return Measured::of(mean, sd / std::sqrt(static_cast<double>(gaps.size())));
}

}  // namespace silo::analysis
